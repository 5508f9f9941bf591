// The build sheet's paper from the browser's locale (web/app/io/paper-size.mjs), in Node: Letter
// where it is the usual paper (the United States and Canada), A4 everywhere else, and A4 for
// a language tag that names no country or is not a tag at all.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { paperForLocales } from '../../web/app/io/paper-size.mjs';

test('Letter for US and Canadian locales, A4 elsewhere', () => {
  for (const tag of ['en-US', 'en-CA', 'fr-CA', 'es-US']) assert.equal(paperForLocales([tag]), 'letter', tag);
  for (const tag of ['en-GB', 'ja-JP', 'ja', 'de-DE', 'en', 'fr'])
    assert.equal(paperForLocales([tag]), 'a4', tag);
});

test('the first usable tag decides; nonsense gives A4', () => {
  assert.equal(paperForLocales([undefined, '', 'en-US', 'en-GB']), 'letter');
  assert.equal(paperForLocales(['en-GB', 'en-US']), 'a4');
  assert.equal(paperForLocales(['not a tag!']), 'a4');
  assert.equal(paperForLocales([]), 'a4');
});
