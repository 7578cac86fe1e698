// dom.test.mjs: www/dom.js's `el`, the one way the page's modules build an element (www/glossary.js, lesson.js,
// embed.js): a name the element has as a property is set as one (id, className, tabIndex, hidden, href), any other
// as an attribute (aria-*), and the children are appended in order; and what the glossary and the lesson built with
// it carries the attributes a screen reader and the keyboard rely on.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('el sets properties and attributes and appends children; the glossary and the lesson carry theirs', async () => {
  const { context, page, errors } = await openApp(env);
  try {
    const made = await page.evaluate(async () => {
      const { el } = await import(new URL('www/dom.js', document.baseURI).href);
      const inner = el('b', {}, 'bold');
      const e = el('section', { id: 'x', className: 'a b', tabIndex: -1, hidden: true, 'aria-labelledby': 'p q' }, 'text ', inner);
      const link = el('a', { href: '#term-fitness', 'aria-describedby': 'hint' });
      return {
        tag: e.tagName, id: e.id, cls: e.className, tab: e.getAttribute('tabindex'), hidden: e.hasAttribute('hidden'),
        labelled: e.getAttribute('aria-labelledby'), html: e.innerHTML, bare: el('p').outerHTML,
        href: link.getAttribute('href'), described: link.getAttribute('aria-describedby'),
      };
    });
    assert.deepEqual(made, {
      tag: 'SECTION', id: 'x', cls: 'a b', tab: '-1', hidden: true, labelled: 'p q', html: 'text <b>bold</b>',
      bare: '<p></p>', href: '#term-fitness', described: 'hint',
    });

    const built = await page.evaluate(() => {
      const attr = (sel, name) => document.querySelector(sel)?.getAttribute(name);
      return {
        term: attr('a.term', 'aria-describedby'),
        hint: document.getElementById('glossary-hint')?.className,
        dfn: attr('#term-fitness', 'tabindex'),
        summary: document.querySelector('#glossary > summary')?.textContent,
        lesson: attr('#lesson', 'aria-labelledby'),
        lessonHidden: document.getElementById('lesson')?.hidden,
        next: [attr('#lesson-next', 'aria-keyshortcuts'), attr('#lesson-next', 'class')],
        open: [document.getElementById('lesson-open')?.textContent, attr('#lesson-open', 'aria-describedby')],
      };
    });
    assert.deepEqual(built, {
      term: 'glossary-hint', hint: 'visually-hidden', dfn: '-1', summary: 'Words used on this page',
      lesson: 'lesson-count lesson-title', lessonHidden: true, next: ['ArrowRight', 'primary'],
      open: ['Lesson', 'lesson-open-help'],
    });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
