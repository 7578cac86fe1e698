// dom.js: the one way the page's modules build an element: its tag, what it is set to, and what it holds.

/**
 * A new `tag` element. Each of `props` is set as the element's property where it has one (id, className, type,
 * textContent, tabIndex, hidden, href, …), else as an attribute (aria-label, aria-describedby, …); `children`
 * (elements or text) are appended.
 */
export function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  for (const [name, value] of Object.entries(props)) {
    if (name in e) e[name] = value;
    else e.setAttribute(name, value);
  }
  e.append(...children);
  return e;
}
