// Puts the actions (actions.mjs) on the page: each one's button runs it and is disabled
// while it is not available, together with the fields it reads (at the same moment, so that
// a keyboard user never finds the button on and its field still off), and each key binding
// runs it where it is heard (the page, or the editor canvas when it has the focus).

/// Wires `actions`; returns { byName, editorKey(event) -> true when handled, refresh() (the
/// buttons follow what is available) }.
export function bindActions(actions) {
  const byName = Object.fromEntries(actions.map((a) => [a.name, a]));
  const isAvailable = (action) => !action.available || action.available();
  const withButtons = actions.filter((a) => a.button);
  for (const action of withButtons) {
    document.getElementById(action.button).addEventListener('click', () => action.perform());
  }
  // the first available action of `scope` whose key this is
  const run = (scope, event) => {
    const action = actions.find((a) => a.scope === scope && a.keyTest?.(event) && isAvailable(a));
    if (!action) return false;
    action.perform(event);
    return true;
  };
  document.addEventListener('keydown', (event) => {
    // text boxes keep their own undo
    if (event.target.matches?.('input[type=text], input[type=number], textarea')) return;
    if (run('page', event)) event.preventDefault();
  });
  return {
    byName,
    editorKey: (event) => run('editor', event),
    refresh() {
      for (const action of withButtons) {
        if (!action.available) continue;
        const disabled = !isAvailable(action);
        for (const id of [action.button, ...(action.fields ?? [])])
          document.getElementById(id).disabled = disabled;
      }
    },
  };
}
