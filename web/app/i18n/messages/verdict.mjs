// The verdict's words: how well it flies, and why not when it does not.
import { addMessages } from '../i18n.mjs';

addMessages('en', {
  'verdict.stars': '{n} of 5 stars',
  'verdict.flies': 'Flies {t_s} s, climbs {cm} cm',
  'verdict.drops': 'Drops in {t_s} s without climbing',
  'verdict.tips': 'Tips over after {t_s} s',
  'verdict.whyOffCentre': 'It tips over: its weight is not on the stick. Try Optimize or move a wing.',
  'verdict.whyWobbles': 'It wobbles and falls over. Try Optimize, or make all wings the same.',
  'verdict.whyNoLift':
    'It does not climb: the wings push too little air down. Tilt them more (10° to 20°) or make them bigger.',
  'verdict.limitSpin': 'From {t_s} s on it stops spinning and falls.',
  'verdict.limitFast': 'From {t_s} s on it falls fast.',
});

addMessages('ja', {
  'verdict.stars': '5つ星の うち {n}つ',
  'verdict.flies': '{t_s} びょう とんで、{cm} cm のぼる',
  'verdict.drops': 'のぼらずに {t_s} びょうで おちる',
  'verdict.tips': '{t_s} びょうで たおれる',
  'verdict.whyOffCentre':
    'たおれるのは、おもさが ぼうの 上に ないからです。「よくする」を ためすか、はねを うごかしてみよう。',
  'verdict.whyWobbles': 'ぐらぐらして たおれます。「よくする」を ためすか、はねを ぜんぶ 同じに してみよう。',
  'verdict.whyNoLift':
    'のぼらないのは、はねが 空気を 下へ あまり おさないからです。はねを もっと かたむけるか（10°〜20°）、大きく してみよう。',
  'verdict.limitSpin': '{t_s} びょうから あとは、回てんが とまって おちます。',
  'verdict.limitFast': '{t_s} びょうから あとは、はやく おちます。',
});
