// The static site: mounts every live figure of the page from the state the notebook left in
// data-state, with a local model in place of the kernel (nothing is sent anywhere). A page
// without figures loads nothing more; one with figures loads JSXGraph once.

/** The model a figure talks to in JupyterLab, kept in the page: get, set, on, off. */
export class LocalModel {
  constructor(state) {
    this.state = { ...state };
    this.listeners = new Map();
  }

  get(name) {
    return this.state[name];
  }

  set(name, value) {
    this.state[name] = value;
    for (const listener of this.listeners.get(`change:${name}`) ?? []) listener();
  }

  save_changes() {} // no kernel to tell

  on(event, listener) {
    if (!this.listeners.has(event)) this.listeners.set(event, new Set());
    this.listeners.get(event).add(listener);
  }

  off(event, listener) {
    this.listeners.get(event)?.delete(listener);
  }
}

const STYLES = ["vendor/jsxgraph.css", "figures.css"];

function stylesheet(name) {
  const link = Object.assign(document.createElement("link"), { rel: "stylesheet", href: new URL(name, import.meta.url) });
  const loaded = new Promise((resolve) => link.addEventListener("load", resolve, { once: true }));
  document.head.append(link);
  return loaded;
}

// A notebook page's cells but the figures' (code, MathJax).
const CELLS = ".jupyter-wrapper .jp-Cell:not(:has(.cubic-figure))";

/**
 * From the first press or key on a figure, the browser skips the cells off screen (figures.css,
 * `cubic-skip-cells`): a figure redraws at every move of a drag, and the page is painted again
 * each time (on notebook 03's page, about 6 ms a frame instead of 1.3). Each cell keeps the
 * height it had: a cell skipped at a guessed height changes the page's length when it comes
 * into view, and the page jumps under the reader's eyes and pointer. A new window size lays
 * the cells out anew until the next press.
 */
function skipCellsOffScreen(document) {
  const root = document.documentElement;
  const skip = (event) => {
    if (root.classList.contains("cubic-skip-cells") || !event.target.closest?.("[data-cubic-figure]")) return;
    const cells = [...document.querySelectorAll(CELLS)];
    const heights = cells.map((cell) => {
      const style = getComputedStyle(cell);
      const edges = ["paddingTop", "paddingBottom", "borderTopWidth", "borderBottomWidth"];
      return cell.getBoundingClientRect().height - edges.reduce((sum, edge) => sum + parseFloat(style[edge]), 0);
    }); // all read before any is written: one layout, not one per cell
    cells.forEach((cell, i) => (cell.style.containIntrinsicSize = `auto ${heights[i]}px`));
    root.classList.add("cubic-skip-cells");
  };
  for (const type of ["pointerdown", "keydown"]) document.addEventListener(type, skip, { capture: true });
  document.defaultView.addEventListener("resize", () => root.classList.remove("cubic-skip-cells"));
}

/** One figure: its app mounted on `root`, from the state the page wrote into it. */
export async function mount(root) {
  const module = await import(`./${root.dataset.cubicFigure}.js`);
  return module[root.dataset.app](root, new LocalModel(JSON.parse(root.dataset.state)));
}

export async function mountAll(document) {
  const figures = [...document.querySelectorAll("[data-cubic-figure]")];
  if (!figures.length) return [];
  skipCellsOffScreen(document);
  await Promise.all(STYLES.map(stylesheet));
  const mounted = [];
  for (const root of figures) mounted.push(await mount(root));
  return mounted;
}

// The mounted figures, for whoever waits for them (the tests do).
globalThis.cubicFigures = mountAll(document);
