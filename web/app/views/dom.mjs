// The one way the app builds DOM: el(tag, props, content) instead of strings into innerHTML.
const kSvgNs = 'http://www.w3.org/2000/svg';

/// A new element with `props` assigned (id, className, type, hidden, ...; a key with a dash,
/// such as data-i18n or aria-label, is set as an attribute) and `content` as its text (a
/// string) or its children (an array of nodes and strings).
export function el(tag, props = {}, content = '') {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (key.includes('-')) node.setAttribute(key, String(value));
    else node[key] = value;
  }
  if (Array.isArray(content)) node.append(...content);
  else if (content) node.textContent = content;
  return node;
}

/// Sets the text of `node` unless it already says that: writing the same text again still
/// replaces its text node, and the page is laid out again (views that follow a drag write
/// their words every frame).
export function setText(node, text) {
  if (node.textContent !== text) node.textContent = text;
}

/// Sets attribute `name` of `node` unless it already has that value (as setText, for the
/// attributes a drag's views write every frame).
export function setAttr(node, name, value) {
  if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}

/// An SVG element with `attrs` set as attributes.
export function svgEl(tag, attrs = {}) {
  const node = document.createElementNS(kSvgNs, tag);
  for (const [name, value] of Object.entries(attrs)) node.setAttribute(name, String(value));
  return node;
}
