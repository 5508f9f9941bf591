// Checks, inside the page, that every string it shows comes from the message catalogue of
// the current language: each text node and each shown attribute (aria-label, title, alt,
// placeholder, label) must match one of the catalogue's texts, a {name} in it standing for
// anything. Strings without a letter (numbers, units like °) and the language names of the
// switch (each in its own language on purpose) are not words to translate.

/// Runs in the page: { lang, foreign: [strings not in the catalogue], missing: [keys] }.
export async function stringsOutsideCatalogue(page) {
  return await page.evaluate(async () => {
    const i18n = await import('./app/i18n/i18n.mjs');
    const lang = i18n.language();
    const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
    const squash = (s) => s.replace(/\s+/g, ' ').trim();
    const patterns = i18n
      .catalogueTexts(lang)
      .map((text) => squash(text))
      .filter((text) => text.replace(/\{\w+\}/g, '').trim() !== '') // a bare "{a}{b}" says nothing
      .map(
        (text) =>
          new RegExp(
            `^${text
              .split(/\{\w+\}/)
              .map(escape)
              .join('.+?')}$`,
            's',
          ),
      );
    const exempt = new Set(i18n.kLanguages.map(({ name }) => name));
    const known = (s) => !/\p{L}/u.test(s) || exempt.has(s) || patterns.some((re) => re.test(s));

    const seen = new Set();
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (node.parentElement.closest('script, style, code')) continue; // code: a Details line
      seen.add(squash(node.textContent));
    }
    for (const element of document.querySelectorAll('*')) {
      for (const name of ['aria-label', 'title', 'alt', 'placeholder', 'label']) {
        if (element.hasAttribute(name)) seen.add(squash(element.getAttribute(name)));
      }
    }
    seen.add(squash(document.title));
    return { lang, foreign: [...seen].filter((s) => s && !known(s)), missing: i18n.missingKeys() };
  });
}
