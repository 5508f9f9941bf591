// What the user is working on, in one place: the design being edited and the chosen wing,
// with undo and redo. Views read both from here; nothing keeps a copy of the selection.
//
// `commit` records one edit. `preview` shows a state without recording it (a drag, a slider
// being moved); the commit that ends the gesture records the whole gesture as one edit,
// measured from the state before the first preview. Every recorded state keeps the wing
// that was chosen when it was left, so undo and redo bring back the selection with it.
export function createHistory(initial, { limit = 200 } = {}) {
  let committed = initial; // the last recorded state
  let current = initial; // what the screen shows (a preview or the committed state)
  let selected = -1; // the chosen wing of the committed state, or -1
  const undoStack = []; // { design, selected }
  const redoStack = [];
  const listeners = new Set();

  const notify = (kind) => {
    for (const fn of listeners) fn(current, kind);
  };
  const leave = (stack) => stack.push({ design: committed, selected });
  const enter = ({ design, selected: chosen }) => {
    committed = current = design;
    selected = chosen;
  };
  // undo and redo: the state on top of `from` comes back, the one left goes onto `to`
  const travel = (from, to, kind) => {
    if (!from.length) return false;
    leave(to);
    enter(from.pop());
    notify(kind);
    return true;
  };

  return {
    get current() {
      return current;
    },
    get committed() {
      return committed;
    },
    /// The chosen wing of the design on screen, or -1.
    get selected() {
      return selected < current.wings.length ? selected : -1;
    },
    canUndo: () => undoStack.length > 0,
    canRedo: () => redoStack.length > 0,
    onChange(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },

    /// Chooses wing `index` (-1: none); not an edit of its own.
    select(index) {
      selected = index;
      notify('select');
    },
    preview(design) {
      current = design;
      notify('preview');
    },
    commit(design) {
      if (design !== committed) {
        leave(undoStack);
        if (undoStack.length > limit) undoStack.shift();
        redoStack.length = 0;
      }
      committed = current = design;
      notify('commit');
    },
    /// Starts over from `design` with no undo or redo and no wing chosen (another design was
    /// opened to edit).
    reset(design) {
      enter({ design, selected: -1 });
      undoStack.length = 0;
      redoStack.length = 0;
      notify('reset');
    },
    /// Drops an uncommitted preview, back to the last recorded state.
    cancel() {
      current = committed;
      notify('cancel');
    },
    undo: () => travel(undoStack, redoStack, 'undo'),
    redo: () => travel(redoStack, undoStack, 'redo'),
  };
}
