// The top view's words: the hints drawn on it and what a stroke that is not a wing gets.
import { addMessages } from '../i18n.mjs';

addMessages('en', {
  'editor.spinsThisWay': 'It spins this way',
  'editor.smallSquare': '1 small square = {mm} mm',
  'editor.startHint1': 'Start inside the dashed circle, draw a wing,',
  'editor.startHint2': 'and come back into the circle.',
  'editor.tooShort': 'Draw a longer line: press, move and let go.',
  'editor.nearStick':
    'Start and finish your line near the stick (inside the dashed circle, {mm} mm from the stick).',
  'editor.tooSmall': 'That wing is too small to fly. Draw a bigger shape, going out from the stick and back.',
  'editor.straight': 'Draw a wing shape, not a straight line: go out from the stick and come back.',
  'editor.crossing': 'The line crosses itself (or the stick). Draw the wing as one loop without crossings.',
  'editor.tooManyWings': 'A copter can have at most {max} wings.',
  'editor.copiesRange': 'Choose between 1 and {max} copies.',
});

addMessages('ja', {
  'editor.spinsThisWay': 'この 向きに まわるよ',
  'editor.smallSquare': '小さい ます 1つ ＝ {mm} mm',
  'editor.startHint1': 'てんせんの 円の 中から はじめて、はねを かいて、',
  'editor.startHint2': '円の 中に もどってきてね。',
  'editor.tooShort': 'もっと 長い 線を かいてね：おして、うごかして、はなす。',
  'editor.nearStick':
    '線は ぼうの 近くで はじめて、ぼうの 近くで おわらせてね（てんせんの 円の 中、ぼうから {mm} mm いない）。',
  'editor.tooSmall':
    'その はねは 小さすぎて とべません。ぼうから 外へ 出て もどる、もっと 大きな かたちを かいてね。',
  'editor.straight': 'まっすぐな 線ではなく、はねの かたちを かいてね：ぼうから 外へ 出て、もどってくる。',
  'editor.crossing':
    '線が 自分と（または ぼうと）交わっています。交わらない 1つの わに なるように かいてね。',
  'editor.tooManyWings': '竹とんぼの はねは {max}まい までです。',
  'editor.copiesRange': '1 から {max} までの 数を えらんでね。',
});
