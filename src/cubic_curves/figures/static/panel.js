// Panels: JSXGraph boards in the course's style (frame, light grid, ticks outside, as
// matplotlib's), and what is drawn on them: lines, arrows, markers, functions of u or t.
//
// Speed: every element is made with needsRegularUpdate false, so JSXGraph's own board update
// (after each drag event) redraws nothing of ours; a change marks what it changed (`touch`)
// and the figure's render() redraws only that, once per change. New limits or a new width
// redraw the whole board once.

import JXG from "./vendor/jsxgraphcore.mjs";
import { STYLE } from "./constants.js";
import { NS, element, same, uid } from "./dom.js";
import { derivativeSamples } from "./math.js";

const STILL = { fixed: true, highlight: false, needsRegularUpdate: false };
const PIXELS_PER_PIECE = 3; // a drawn curve is straight over at most this many pixels
const MIN_JOINT_SPACING = 6; // pixels between dotted joints (closer, they are a grey wash)
const MIN_TICK_SPACING = 36; // pixels between ticks at the knots (closer, labels overlap)
export const NAMED = 26; // at most this many points or arrows carry their names (more: a smear)
const SCREEN = 1e6; // pixels: a point farther off the board than this is left out of a path

/** Ticks like matplotlib's MaxNLocator(TICKS, steps 1, 2, 5, 10): a nice step for a range. */
function tickStep(span, count) {
  const raw = span / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  return power * STYLE.tick_steps.find((step) => step * power >= raw - 1e-12 * raw);
}

function ticksIn(low, high, step) {
  const ticks = [];
  for (let k = Math.ceil(low / step - 1e-9); k * step <= high + 1e-9 * step; k++) ticks.push(k * step);
  return ticks;
}

function fixedLine(colour, width, extra = {}) {
  return { ...STILL, strokeColor: colour, strokeWidth: width, ...extra };
}

export function textStyle(size, extra = {}) {
  return {
    ...STILL,
    fontSize: size,
    display: "internal", // SVG text: prints, scales, needs no HTML overlay
    strokeColor: STYLE.palette.text,
    cssDefaultStyle: `font-family: ${STYLE.font_family};`,
    ...extra,
  };
}

export class Panel {
  /**
   * options: {title, limits [xmin, xmax, ymin, ymax], x, y (axis labels), equal (equal
   * aspect), aspect (height / width of the frame when not equal), grid (false: none, as in
   * plotting's Q''(t) panels, whose joints are the lines that matter), ticks: x positions
   * (null: chosen as matplotlib's)}
   */
  constructor(figure, { title, limits, x, y, equal = false, aspect = 0.75, grid = true, ticks = null }) {
    this.figure = figure;
    this.limits = limits;
    this.equal = equal;
    this.aspect = aspect;
    this.showGrid = grid;
    this.xTicks = ticks;
    this.scale = 1;
    this.touched = new Set();
    this.whole = true; // the whole board is drawn at the next render
    const id = uid("board");
    this.box = element("div", { id, class: `${NS}__board` });
    this.legendList = element("ul", { class: `${NS}__legend` });
    this.caption = element("figcaption", { id: `${id}-title`, class: `${NS}__title` }, title);
    this.element = element("figure", { class: `${NS}__panel` }, this.caption, this.box, this.legendList);
    figure.body.append(this.element);
    this.box.style.height = `${this.heightFor(this.width || 400)}px`;
    // The element itself, not its id: a view JupyterLab has already detached (a cell run
    // again while the library loads) still mounts instead of failing to find its container.
    this.board = JXG.JSXGraph.initBoard(this.box, {
      boundingbox: [limits[0], limits[3], limits[1], limits[2]],
      keepAspectRatio: false, // the bounding box is computed below, margins included
      axis: false,
      grid: false,
      showCopyright: false,
      showNavigation: false,
      showInfobox: false,
      showFullscreen: false,
      showScreenshot: false,
      pan: { enabled: false },
      zoom: { enabled: false, wheel: false },
      keyboard: { enabled: false }, // the points handle their own keys (Shift = larger steps)
      resize: { enabled: false }, // the ResizeObserver below keeps the aspect
      maxFrameRate: 1000, // JSXGraph drops moves closer than 1/40 s by default: every one counts
      moveTarget: document, // a drag goes on when the pointer leaves the board
      renderer: "svg",
    });
    // JSXGraph keeps the board's place on the page for a second after each pointer event; a
    // page scrolled (or laid out anew) in that second made the next press miss every point. A
    // press reads the place afresh (the capture phase runs before JSXGraph's own listener).
    this.box.addEventListener("pointerdown", () => (this.board.cPos = []), { capture: true });
    // JSXGraph makes the board a region, a landmark of the page; a page with two figures of
    // one app would list two landmarks of one name. A board is a group inside its figure's,
    // named by its caption.
    this.box.setAttribute("role", "group");
    this.box.removeAttribute("aria-label");
    this.box.setAttribute("aria-labelledby", this.caption.id);
    // JSXGraph recomputes the CSS transforms of every ancestor at each pointer move (one
    // getComputedStyle each, a millisecond in a deep page); during a drag they stay the same.
    const transforms = this.board.updateCSSTransforms.bind(this.board);
    this.board.updateCSSTransforms = () => {
      if (this.board.mode !== this.board.BOARD_MODE_DRAG || !this.board.cssTransMat) transforms();
      return this.board;
    };
    // matplotlib's "--" and ":" as two more JSXGraph dash patterns (JSXGraph scales them by
    // half the line width).
    const patterns = this.board.renderer.dashArray;
    patterns.push(STYLE.dash.map((length) => 2 * length), [0.2, 3.2]);
    this.dash = patterns.length - 1;
    this.dots = patterns.length;
    this.frame = this.board.create("curve", [[], []], { ...fixedLine(STYLE.palette.frame, 1.5), layer: 9 });
    this.grid = this.board.create("curve", [[], []], { ...fixedLine(STYLE.palette.grid, 1), layer: 0 });
    this.tickLabels = []; // a pool: new limits reuse them, never remove and make them again
    const font = () => this.scale * STYLE.font_size;
    this.axisLabels = [
      this.board.create("text", [0, 0, x], textStyle(font, { anchorX: "middle", anchorY: "top" })),
      this.board.create("text", [0, 0, y], textStyle(font, { anchorX: "left", anchorY: "middle" })),
    ];
    this.observer = new ResizeObserver(() => this.fit());
    this.observer.observe(this.element);
  }

  /** Redraw these elements at the next render (what a change moved or restyled). */
  touch(...elements) {
    for (const item of elements) this.touched.add(item);
  }

  /** Draw what changed since the last render: the whole board after new limits, else the touched. */
  render() {
    if (this.whole) {
      if (this.board.isSuspendedUpdate) this.board.unsuspendUpdate(); // one full update
      else this.board.fullUpdate();
    } else {
      for (const item of this.touched) {
        item.needsUpdate = true;
        if (item.label) item.label.needsUpdate = true; // a point's name moves with it
        item.update().updateVisibility().updateRenderer();
      }
    }
    this.whole = false;
    this.touched.clear();
  }

  /** The column's width in whole pixels, rounded down: the board never overflows it. */
  get width() {
    return Math.floor(this.element.getBoundingClientRect().width);
  }

  /** Pixels around the frame for the tick and axis labels, as matplotlib leaves them. */
  get margins() {
    const s = this.scale;
    return { left: 66 * s, right: 14 * s, top: 12 * s, bottom: 56 * s };
  }

  /** The frame's size in pixels for a board `width` pixels wide. */
  frameSize(width) {
    const { left, right, top, bottom } = this.margins;
    const [xmin, xmax, ymin, ymax] = this.limits;
    const inner = Math.max(width - left - right, 10);
    const height = inner * (this.equal ? (ymax - ymin) / (xmax - xmin) : this.aspect);
    return [inner, height, height + top + bottom];
  }

  heightFor(width) {
    return Math.round(this.frameSize(width)[2]);
  }

  /** Follow the column's width: a new size, the same limits (and equal aspect if asked). */
  fit() {
    this.setLimits(this.limits, true);
    this.figure.render();
  }

  /**
   * New limits [xmin, xmax, ymin, ymax] (or a new width): the board's size, frame, grid, ticks
   * and labels follow at the next render. Unchanged limits cost nothing.
   */
  setLimits(limits, resized = false) {
    if (!resized && same(limits, this.limits) && this.drawn) return;
    this.limits = limits;
    this.board.suspendUpdate(); // resizing, new bounds and axes: drawn once, at the render
    const width = this.width || this.board.canvasWidth;
    // Fonts and lines shrink with a narrow column as the site's pictures do (at most 1:1).
    this.scale = Math.min(1, Math.max(0.7, width / STYLE.panel_width));
    this.element.style.setProperty("--cubic-scale", this.scale);
    const [inner, frameHeight, height] = this.frameSize(width);
    if (width !== this.board.canvasWidth || Math.round(height) !== this.board.canvasHeight) {
      this.box.style.height = `${Math.round(height)}px`;
      this.board.resizeContainer(width, Math.round(height), false, true);
    }
    const { left, right, top, bottom } = this.margins;
    const [xmin, xmax, ymin, ymax] = limits;
    const [unitX, unitY] = [inner / (xmax - xmin), frameHeight / (ymax - ymin)];
    this.board.setBoundingBox(
      [xmin - left / unitX, ymax + top / unitY, xmax + right / unitX, ymin - bottom / unitY],
      false,
    );
    this.drawAxes();
    this.drawn = true;
    this.whole = true;
    this.figure.resized(this);
  }

  /** The frame, the light grid and the tick labels outside the frame, in matplotlib's manner. */
  drawAxes() {
    const [xmin, xmax, ymin, ymax] = this.limits;
    const [px, py] = [1 / this.board.unitX, 1 / this.board.unitY];
    const count = this.board.canvasWidth < 360 ? STYLE.ticks - 2 : STYLE.ticks;
    const xs = this.xTicks ?? ticksIn(xmin, xmax, tickStep(xmax - xmin, count));
    const ys = ticksIn(ymin, ymax, tickStep(ymax - ymin, count));
    this.frame.dataX = [xmin, xmax, xmax, xmin, xmin];
    this.frame.dataY = [ymin, ymin, ymax, ymax, ymin];
    this.grid.dataX = [...xs.flatMap((x) => [x, x, NaN]), ...ys.flatMap(() => [xmin, xmax, NaN])];
    this.grid.dataY = [...xs.flatMap(() => [ymin, ymax, NaN]), ...ys.flatMap((y) => [y, y, NaN])];
    this.grid.setAttribute({ visible: this.showGrid });
    const size = () => this.scale * STYLE.tick_font_size;
    const labels = [
      // ticks at the knots (chord knots: 3.6124…) read to three digits, as plotting's knot ticks
      ...xs.map((x) => [x, ymin - 5 * py, this.xTicks ? Number(x.toPrecision(3)) : x, "middle", "top"]),
      ...ys.map((y) => [xmin - 6 * px, y, y, "right", "middle"]),
    ];
    while (this.tickLabels.length < labels.length) {
      this.tickLabels.push(this.board.create("text", [0, 0, ""], textStyle(size)));
    }
    this.tickLabels.forEach((label, k) => {
      const shown = k < labels.length;
      if (label.visProp.visible !== shown) label.setAttribute({ visible: shown });
      if (!shown) return;
      const [x, y, value, anchorX, anchorY] = labels[k];
      label.setAttribute({ anchorX, anchorY });
      label.setCoords(x, y);
      const text = this.figure.tick(value);
      if (label.plaintext !== text) label.setText(text);
    });
    const fontSize = size();
    this.axisLabels[0].setCoords((xmin + xmax) / 2, ymin - (8 + 1.1 * fontSize) * py);
    this.axisLabels[1].setCoords(xmin - (this.margins.left - 2) * px, (ymin + ymax) / 2);
  }

  /** A new title (the caption above the board), e.g. when the degree changes. */
  setTitle(text) {
    if (this.caption.textContent !== text) this.caption.textContent = text;
  }

  /** New x positions of the ticks (the joints of Q''(t)): drawn with the next limits. */
  setTicks(ticks) {
    if (same(ticks, this.xTicks)) return;
    this.xTicks = ticks;
    this.drawn = false;
  }

  /** Data units per screen pixel (the same on both axes with equal aspect). */
  get pixel() {
    return 1 / this.board.unitX;
  }

  /** The legend below the board: [{label, colour, dash (bool), dots (bool), marker (bool)}]. */
  legend(entries) {
    this.legendList.replaceChildren(
      ...entries.map(({ label, colour, dash = false, dots = false, marker = false }) => {
        const swatch = document.createElementNS("http://www.w3.org/2000/svg", "svg");
        const width = STYLE.line_width * 0.8;
        swatch.setAttribute("viewBox", "0 0 36 12");
        swatch.setAttribute("aria-hidden", "true");
        swatch.classList.add(`${NS}__swatch`);
        const pattern = dash
          ? ` stroke-dasharray="${STYLE.dash.map((v) => v * width).join(" ")}"`
          : dots
            ? ` stroke-dasharray="0.1 ${1.6 * width}" stroke-linecap="round"`
            : "";
        swatch.innerHTML = marker
          ? `<circle cx="18" cy="6" r="5" fill="${colour}"/>`
          : `<line x1="1" y1="6" x2="35" y2="6" stroke="${colour}" stroke-width="${width}"${pattern}/>`;
        return element("li", {}, swatch, label);
      }),
    );
  }

  destroy() {
    this.observer.disconnect();
    JXG.JSXGraph.freeBoard(this.board);
  }
}

// ------------------------------------------------------------------ what is drawn

/** A line through data arrays (NaN breaks it): a curve, Q''(t), a basis function; `fill`
 * fills its closed pieces (a convex hull), `opacity` lets what is below show through. */
export class Line {
  constructor(panel, colour, { width = STYLE.line_width, dash = false, dots = false, layer = 5, fill = false, opacity = 1 } = {}) {
    this.panel = panel;
    const pattern = dash ? panel.dash : dots ? panel.dots : 0;
    const extra = { dash: pattern, dashScale: true, layer, lineCap: dots ? "round" : "butt", strokeOpacity: opacity };
    if (fill) Object.assign(extra, { fillColor: colour, fillOpacity: opacity, lineJoin: "miter" });
    this.element = panel.board.create("curve", [[], []], fixedLine(colour, () => panel.scale * width, extra));
  }

  /**
   * Its points: arrays of x and y. Drawn at once as one SVG path written here (JSXGraph's
   * own curve update costs microseconds a point: 1000 tangents and Q'' of 1000 segments would
   * take a frame); JSXGraph draws the same data when the whole board is drawn (new limits).
   */
  set(xs, ys) {
    this.element.dataX = xs;
    this.element.dataY = ys;
    const node = this.element.rendNode;
    if (this.panel.whole || !this.element.visPropCalc.visible || !node) {
      this.panel.touch(this.element);
      return;
    }
    const board = this.panel.board;
    const [ox, oy] = [board.origin.scrCoords[1], board.origin.scrCoords[2]];
    const [ux, uy] = [board.unitX, board.unitY];
    let path = "";
    let move = true;
    for (let k = 0; k < xs.length; k++) {
      const sx = ox + xs[k] * ux;
      const sy = oy - ys[k] * uy;
      if (!(Math.abs(sx) < SCREEN && Math.abs(sy) < SCREEN)) {
        move = true; // NaN breaks the line, as in JSXGraph; so does a point far off screen
        continue;
      }
      path += `${move ? "M" : "L"}${Math.round(sx * 10) / 10} ${Math.round(sy * 10) / 10}`;
      move = false;
    }
    node.setAttribute("d", path || "M 0 0");
  }

  show(visible) {
    if (this.element.visProp.visible === visible) return;
    this.element.setAttribute({ visible });
    this.panel.touch(this.element);
  }
}

/** A line through data arrays (see Line), drawn solid, dashed (`dash`) or dotted (`dots`). */
export function line(panel, colour, options = {}) {
  return new Line(panel, colour, options);
}

/**
 * Arrows from starts to ends ([x, y] each) as one filled path, shafts and heads: one element
 * however many arrows, so 1000 tangents cost what one does. `set(starts, ends)`.
 */
export class Arrows extends Line {
  /** `names(i)`, if given, writes each arrow's name at its tip (P0', P1', … as the points'). */
  constructor(panel, colour, { names = null } = {}) {
    super(panel, colour, { width: STYLE.line_width * 0.6, layer: 6, fill: true });
    this.names = names;
    this.labels = []; // a pool: a new count of arrows reuses them
  }

  set(starts, ends) {
    if (this.names) this.label(starts, ends);
    const panel = this.panel;
    const head = 3.2 * panel.scale * STYLE.line_width * panel.pixel;
    const xs = [];
    const ys = [];
    starts.forEach(([x0, y0], i) => {
      const [x1, y1] = ends[i];
      const length = Math.hypot(x1 - x0, y1 - y0);
      if (length === 0) return;
      const [ux, uy] = [(x1 - x0) / length, (y1 - y0) / length];
      const size = Math.min(head, length);
      const [bx, by] = [x1 - size * ux, y1 - size * uy];
      const [wx, wy] = [(-uy * size) / 2.4, (ux * size) / 2.4];
      xs.push(x0, bx, NaN, x1, bx + wx, bx - wx, x1, NaN);
      ys.push(y0, by, NaN, y1, by + wy, by - wy, y1, NaN);
    });
    super.set(xs, ys);
  }

  /** Each arrow's name beside its tip, as a point's beside it; none when there are too many,
   * or where `names(i, count)` gives none (a tip that is a handle has its own). Near the
   * board's right edge a name goes to the left of its tip, not off the board. */
  label(starts, ends) {
    const panel = this.panel;
    const count = ends.length <= NAMED ? ends.length : 0;
    while (this.labels.length < count) {
      const text = panel.board.create("text", [0, 0, ""], textStyle(() => panel.scale * STYLE.font_size, { offset: [8, 10], layer: 9 }));
      text.rendNode?.setAttribute("aria-hidden", "true"); // the points' own names are spoken
      this.labels.push(text);
    }
    const [left, , right] = panel.board.getBoundingBox();
    this.labels.forEach((text, i) => {
      const name = i < count ? this.names(i, count) : null;
      const visible = Boolean(name) && (ends[i][0] !== starts[i][0] || ends[i][1] !== starts[i][1]);
      let changed = text.visProp.visible !== visible;
      if (visible) {
        const anchorX = ends[i][0] > right - 0.15 * (right - left) ? "right" : "left";
        changed ||= text.plaintext !== name || text.X() !== ends[i][0] || text.Y() !== ends[i][1] || text.visProp.anchorx !== anchorX;
        if (text.plaintext !== name) text.setText(name);
        if (text.X() !== ends[i][0] || text.Y() !== ends[i][1]) text.setCoords(ends[i][0], ends[i][1]);
        if (text.visProp.anchorx !== anchorX) text.setAttribute({ anchorX, offset: [anchorX === "right" ? -8 : 8, 10] });
      }
      if (text.visProp.visible !== visible) text.setAttribute({ visible });
      if (changed) panel.touch(text); // the arrows are set at every frame of a drag
    });
  }
}

export function arrows(panel, colour, options = {}) {
  return new Arrows(panel, colour, options);
}

/** A dot that is not moved by hand, e.g. Q(u) on its curve: `place([x, y])`, `show(visible)`. */
export class Marker {
  constructor(panel, colour, { size = STYLE.marker_size * 0.6, layer = 7 } = {}) {
    this.panel = panel;
    this.element = panel.board.create("point", [0, 0], {
      ...STILL,
      withLabel: false,
      showInfobox: false,
      size,
      fillColor: colour,
      strokeColor: STYLE.palette.background,
      strokeWidth: 2,
      layer,
    });
    this.element.rendNode.setAttribute("aria-hidden", "true");
  }

  place([x, y]) {
    if (this.element.X() === x && this.element.Y() === y) return;
    this.element.setPositionDirectly(JXG.COORDS_BY_USER, [x, y]);
    this.panel.touch(this.element);
  }

  show(visible) {
    if (this.element.visProp.visible === visible) return;
    this.element.setAttribute({ visible });
    this.panel.touch(this.element);
  }
}

/**
 * A word on the board beside a data position, `offset` pixels right and up, in the board's font
 * (a tangent's name P0' beside its arrow): `place([x, y])`, `show(visible)`.
 */
export class Label {
  constructor(panel, text, { offset = [8, 10], layer = 9 } = {}) {
    this.panel = panel;
    this.offset = offset;
    const size = () => panel.scale * STYLE.font_size;
    this.element = panel.board.create("text", [0, 0, text], textStyle(size, { anchorX: "left", anchorY: "bottom", layer }));
  }

  place([x, y]) {
    const board = this.panel.board;
    const [ax, ay] = [x + this.offset[0] / board.unitX, y + this.offset[1] / board.unitY];
    if (this.element.X() === ax && this.element.Y() === ay) return;
    this.element.setCoords(ax, ay);
    this.panel.touch(this.element);
  }

  show(visible) {
    if (this.element.visProp.visible === visible) return;
    this.element.setAttribute({ visible });
    this.panel.touch(this.element);
  }
}

/**
 * The joints of a spline in a panel over t: dotted uprights at the inner knots and ticks at
 * every knot, as plotting's Q''(t) panels, each left out where it would crowd (uprights
 * closer than MIN_JOINT_SPACING pixels, ticks closer than MIN_TICK_SPACING: then the ticks are
 * chosen as on any axis). `set(knots)` after the panel's limits.
 */
export class Joints {
  constructor(panel) {
    this.panel = panel;
    this.lines = line(panel, STYLE.palette.joint, { width: 2, dots: true, layer: 1 });
  }

  set(knots) {
    const panel = this.panel;
    const seen = [knots, panel.limits, panel.board.canvasWidth];
    if (same(seen, this.seen)) return; // as drawn
    this.seen = seen;
    const [xmin, xmax, ymin, ymax] = panel.limits;
    let step = Infinity;
    for (let i = 1; i < knots.length; i++) step = Math.min(step, knots[i] - knots[i - 1]);
    const spacing = (step / (xmax - xmin)) * panel.frameSize(panel.board.canvasWidth)[0];
    panel.setTicks(spacing >= MIN_TICK_SPACING ? knots.slice() : null);
    panel.setLimits(panel.limits); // the new ticks, if they changed
    const xs = [];
    const ys = [];
    if (spacing >= MIN_JOINT_SPACING) {
      for (const knot of knots.slice(1, -1)) {
        xs.push(knot, knot, NaN);
        ys.push(ymin, ymax, NaN);
      }
    }
    this.lines.set(xs, ys);
  }
}

export const COMPONENT_DASH = [false, true]; // x solid, y dashed, as matplotlib's derivative plots
export const DERIVATIVE_SAMPLES = { 1: 32, 2: 2, 3: 2 }; // per segment: Q' quadratic, Q'' linear, Q''' constant

/**
 * A panel of Q^(nu)(t) across the joints, as plotting's derivative_plot: the x and y components
 * (solid, dashed) in `colour`, the joints dotted, the zero line; its limits stay while the lines
 * fit them (plotting's DerivativeArtists.fit). `draw(spline)`; `panel` is its Panel.
 */
export class Derivative {
  constructor(figure, { title, nu, colour }) {
    this.nu = nu;
    this.panel = figure.panel({ title, limits: [0, 1, -1, 1], x: figure.text("t"), y: "", grid: false });
    this.joints = new Joints(this.panel);
    this.zero = line(this.panel, STYLE.palette.frame, { width: 1, layer: 2 });
    this.lines = COMPONENT_DASH.map((dash) => line(this.panel, colour, { dash, layer: 5 }));
    this.range = null;
  }

  draw(spline) {
    const [t, values] = derivativeSamples(spline, this.nu, DERIVATIVE_SAMPLES[this.nu]);
    this.lines.forEach((curve, axis) => curve.set(t, values.map((v) => v[axis])));
    this.range = fitted(this.range, values);
    const [tmin, tmax] = spline.domain;
    this.panel.setLimits([tmin, tmax, ...this.range]);
    this.joints.set(spline.knots);
    this.zero.set([tmin, tmax], [0, 0]);
  }
}

/**
 * The y limits of a panel of values over t (κ(t), a speed, a length), as plotting's
 * DerivativeArtists.fit: `range` ([low, high] or null) is kept while the values (numbers, or
 * rows of numbers; NaN skipped) lie inside it and fill at least half of it; else their span with
 * a margin. Small moves keep the frame still.
 */
export function fitted(range, values) {
  let [low, high] = [Infinity, -Infinity];
  for (const value of values.flat()) {
    if (value < low) low = value; // NaN compares false
    if (value > high) high = value;
  }
  if (low > high) [low, high] = [-1, 1]; // nothing to show
  const [bottom, top] = range ?? [Infinity, -Infinity];
  if (bottom <= low && high <= top && high - low >= 0.5 * (top - bottom)) return range;
  const margin = Math.max(0.15 * (high - low), 0.5);
  return [low - margin, high + margin];
}

/**
 * Dots at data positions drawn as one path, each a round cap on a piece of length zero (Q at
 * equal steps of t, at equal lengths): `place(positions)`, `show(visible)`; `size` in pixels.
 */
export class Dots extends Line {
  constructor(panel, colour, { size = STYLE.marker_size * 0.6, layer = 7 } = {}) {
    super(panel, colour, { width: size, layer });
    this.element.setAttribute({ lineCap: "round" });
  }

  place(positions) {
    this.set(
      positions.flatMap(([x]) => [x, x, NaN]),
      positions.flatMap(([, y]) => [y, y, NaN]),
    );
  }
}

/**
 * Functions of one parameter (u or t) in one panel, e.g. the basis functions: each a line in
 * its colour, its value at the current parameter a dot on it, the parameter a dotted upright
 * line, and (optional) their sum dotted. `draw(parameters, values, at, valuesAt)` with
 * values[k][i] = f_i(parameters[k]) and valuesAt[i] = f_i(at); the count may change.
 */
export class Functions {
  constructor(panel, { colours = STYLE.basis_colours, sum = false } = {}) {
    this.panel = panel;
    this.colours = colours;
    this.lines = [];
    this.dots = [];
    this.at = line(panel, STYLE.palette.joint, { width: 2, dots: true, layer: 1 });
    this.sum = sum ? line(panel, STYLE.palette.frame, { width: 2.5, dots: true, layer: 6 }) : null;
  }

  /** The colour of function i (as plotting's basis figures colour it). */
  colour(i) {
    return this.colours[i % this.colours.length];
  }

  draw(parameters, values, at, valuesAt) {
    const count = valuesAt.length;
    while (this.lines.length < count) {
      const i = this.lines.length;
      this.lines.push(line(this.panel, this.colour(i), { layer: 4 }));
      this.dots.push(new Marker(this.panel, this.colour(i)));
    }
    this.lines.forEach((curve, i) => {
      const shown = i < count;
      curve.show(shown);
      this.dots[i].show(shown);
      if (!shown) return;
      curve.set(parameters, values.map((row) => row[i]));
      this.dots[i].place([at, valuesAt[i]]);
    });
    const [, , ymin, ymax] = this.panel.limits;
    this.at.set([at, at], [ymin, ymax]);
    if (this.sum) this.sum.set(parameters, values.map((row) => row.reduce((a, b) => a + b, 0)));
  }
}

/**
 * A piecewise Hermite curve (math.js's HermiteSpline, 2-D) sampled for drawing: each segment
 * in as many pieces as it is long on screen (about one per PIXELS_PER_PIECE pixels of its
 * Bézier control polygon, which is at least as long as the segment), at least 1 and at most
 * `most`, so 1000 tiny segments cost what their pixels need. `pixel`: data units per pixel.
 * Returns [xs, ys]; every segment starts and ends exactly at its points.
 */
export function splinePath(spline, pixel, most = STYLE.samples_per_segment) {
  const xs = [];
  const ys = [];
  const rows = spline.table(0);
  spline.steps.forEach((h, i) => {
    const [p0, p1, t0, t1] = [spline.points[i], spline.points[i + 1], spline.tangents[i], spline.tangents[i + 1]];
    const b1 = [p0[0] + (h * t0[0]) / 3, p0[1] + (h * t0[1]) / 3];
    const b2 = [p1[0] - (h * t1[0]) / 3, p1[1] - (h * t1[1]) / 3];
    const polygon = Math.hypot(b1[0] - p0[0], b1[1] - p0[1]) + Math.hypot(b2[0] - b1[0], b2[1] - b1[1]) + Math.hypot(p1[0] - b2[0], p1[1] - b2[1]);
    const pieces = Math.min(most, Math.max(1, Math.ceil(polygon / (PIXELS_PER_PIECE * pixel))));
    const [a, b, c, d] = rows[i];
    for (let k = i === 0 ? 0 : 1; k <= pieces; k++) {
      const u = k / pieces;
      xs.push(((a[0] * u + b[0]) * u + c[0]) * u + d[0]);
      ys.push(((a[1] * u + b[1]) * u + c[1]) * u + d[1]);
    }
    xs[xs.length - 1] = p1[0]; // exactly at the point, as the samples of numeric are
    ys[ys.length - 1] = p1[1];
  });
  return [xs, ys];
}
