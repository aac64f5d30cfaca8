// What a student moves: points of a curve and handles that are not (tangent tips, control
// points), by mouse, finger or keyboard, in one panel or in several at once.

import JXG from "./vendor/jsxgraphcore.mjs";
import { STYLE } from "./constants.js";
import { suppressed } from "./dom.js";
import { NAMED, textStyle } from "./panel.js";

const KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/**
 * Points that the mouse, a finger or the keyboard moves. Each is focusable (Tab), moves with
 * the arrow keys (Shift: larger steps) and has a name for screen readers ("P2, x 3.0, y 1.0",
 * the figure's "point name"); `onMove(index, [x, y], final)` hears every move (final: the key
 * press or the release that ends a drag), `onFocus(index)` every focus and press.
 *
 * options: names (index -> its name: i => `P${i}`, or `B${i}`, `P${i}'`), handle (true for
 * handles that are not points of the curve: data-handle="i" instead of data-point="i"),
 * colour, size, step and bigStep (arrow keys without and with Shift), focusable (false for
 * the copies SharedPoints shows in other panels: dragged there, but not in the Tab order).
 */
export class MovablePoints {
  constructor(panel, options) {
    const { names, onMove, onFocus = () => {}, handle = false, colour = STYLE.palette.points } = options;
    Object.assign(this, { panel, names, onMove, onFocus, handle, colour });
    this.size = options.size ?? STYLE.marker_size / 2;
    this.step = options.step ?? 0.1;
    this.bigStep = options.bigStep ?? 1;
    this.focusable = options.focusable ?? true;
    this.points = [];
    this.spoken = []; // each point's accessible name as last written (only news is written)
    this.ring = null;
  }

  /** Make or remove points until there are as many as `positions`, then move those that moved. */
  place(positions) {
    const board = this.panel.board;
    if (this.points.length > positions.length) {
      board.removeObject(this.points.splice(positions.length)); // one board update for all
      this.spoken.length = positions.length;
    }
    if (this.points.length < positions.length) {
      board.suspendUpdate(); // drawn once, at the next render
      this.panel.whole = true;
      while (this.points.length < positions.length) this.points.push(this.create(this.points.length));
      const named = positions.length <= NAMED;
      for (const point of this.points) if (point.visProp.withlabel !== named) point.setAttribute({ withLabel: named });
    }
    const figure = this.panel.figure;
    positions.forEach(([x, y], i) => {
      const point = this.points[i];
      if (point.X() !== x || point.Y() !== y) {
        point.setPositionDirectly(JXG.COORDS_BY_USER, [x, y]);
        this.panel.touch(point);
      } else if (this.spoken[i] !== undefined) {
        return;
      }
      if (!this.focusable) return;
      const spoken = figure.text("point name", { name: this.names(i), x: figure.number(x), y: figure.number(y) });
      if (spoken !== this.spoken[i]) point.rendNode.setAttribute("aria-label", spoken);
      this.spoken[i] = spoken;
    });
  }

  create(index) {
    const point = this.panel.board.create("point", [0, 0], {
      name: this.names(index),
      size: this.size,
      fillColor: this.colour,
      strokeColor: this.colour,
      highlightFillColor: this.colour,
      highlightStrokeColor: STYLE.palette["selected point"],
      showInfobox: false,
      transitionDuration: 0, // a highlight changes at once: no frames of colour animation
      needsRegularUpdate: false, // moved by us (render) or by JSXGraph's drag, never by a board update
      withLabel: false,
      layer: 8,
      label: textStyle(() => this.panel.scale * STYLE.font_size, { offset: [8, 10] }),
    });
    const node = suppressed(point.rendNode);
    node.dataset[this.handle ? "handle" : "point"] = index;
    node.setAttribute("tabindex", this.focusable ? "0" : "-1");
    if (this.focusable) {
      node.setAttribute("role", "button");
      node.setAttribute("aria-roledescription", this.panel.figure.text(this.handle ? "movable handle" : "movable point"));
      node.addEventListener("focus", () => this.onFocus(index));
      node.addEventListener("keydown", (event) => this.key(index, event));
    } else {
      node.setAttribute("aria-hidden", "true");
    }
    point.on("down", () => this.onFocus(index));
    point.on("drag", () => {
      this.panel.touch(point); // JSXGraph drew the point; its name follows at the render
      this.onMove(index, [point.X(), point.Y()], false);
    });
    point.on("up", () => this.onMove(index, [point.X(), point.Y()], true));
    return point;
  }

  key(index, event) {
    const direction = KEYS[event.key];
    if (!direction) return;
    event.preventDefault(); // the page does not scroll
    const step = event.shiftKey ? this.bigStep : this.step;
    const point = this.points[index];
    this.onMove(index, [point.X() + direction[0] * step, point.Y() + direction[1] * step], true);
  }

  /** Ring the chosen point (the one the sliders move). */
  select(index) {
    const point = this.points[index];
    if (!point) return;
    this.ring ??= this.panel.board.create("point", [0, 0], {
      fixed: true,
      highlight: false,
      needsRegularUpdate: false,
      withLabel: false,
      showInfobox: false,
      size: STYLE.marker_size,
      fillOpacity: 0,
      strokeColor: STYLE.palette["selected point"],
      strokeWidth: 2.5,
      layer: 7,
    });
    this.ring.rendNode.setAttribute("aria-hidden", "true");
    if (this.ring.X() === point.X() && this.ring.Y() === point.Y()) return;
    this.ring.setPositionDirectly(JXG.COORDS_BY_USER, [point.X(), point.Y()]);
    this.panel.touch(this.ring);
  }
}

/**
 * One set of movable points shown in several panels (e.g. the same points under three kinds
 * of knots): dragged in any panel; focusable and named in the first only, so Tab and screen
 * readers meet each point once. Options as MovablePoints'.
 */
export class SharedPoints {
  constructor(panels, options) {
    this.sets = panels.map((panel, k) => new MovablePoints(panel, { ...options, focusable: k === 0 }));
  }

  place(positions) {
    for (const set of this.sets) set.place(positions);
  }

  select(index) {
    for (const set of this.sets) set.select(index);
  }
}

/** A point clamped into the limits [xmin, xmax, ymin, ymax]. */
export function clamp([x, y], [xmin, xmax, ymin, ymax]) {
  return [Math.min(Math.max(x, xmin), xmax), Math.min(Math.max(y, ymin), ymax)];
}

/** Tangent vectors from (angle in degrees, length) pairs, as the Python apps' polar_tangents. */
export function polar(pairs) {
  return pairs.map(([angle, length]) => {
    const radians = angle * (Math.PI / 180);
    return [length * Math.cos(radians), length * Math.sin(radians)];
  });
}

/** The tips of arrows drawn from `starts` along `vectors`, each at `scale` of its length. */
export function tipsOf(starts, vectors, scale) {
  return starts.map((p, i) => [p[0] + scale * vectors[i][0], p[1] + scale * vectors[i][1]]);
}

/** The tangent whose arrow, drawn from `point` at `scale` of its length, ends at `tip`, as
 * {length, angle}: at most `maxLength` long, its angle (degrees) within ±`maxAngle`. A tangent
 * of length 0 has no direction: it keeps its angle (none is given). */
export function tangentFromTip(point, tip, scale, maxLength, maxAngle) {
  const [dx, dy] = [(tip[0] - point[0]) / scale, (tip[1] - point[1]) / scale];
  const length = Math.min(Math.hypot(dx, dy), maxLength);
  const change = { length };
  if (length > 0) change.angle = Math.min(Math.max((Math.atan2(dy, dx) * 180) / Math.PI, -maxAngle), maxAngle);
  return change;
}
