// Export, live (cubic_curves.figures.export): a natural spline as the cubic Bézier segments an SVG
// path is made of — each segment's control points, the spline sampled by its evaluator (dashed),
// and the SVG path data numeric writes, shown below and drawn by the browser's own SVG renderer.

import { APPS, KNOT_KINDS, STYLE } from "./constants.js";
import { Dots, MovablePoints, PointsFigure, line, mountable, splinePath } from "./figure.js";
import { bezierSegments, naturalSpline, resolveKnots, svgPath } from "./math.js";

const { ends: ENDS, max_digits: MAX_DIGITS } = APPS.ExportApp.shared; // the traits' values and range
const SVG = "http://www.w3.org/2000/svg";
const PATH_WIDTH = STYLE.line_width * 1.6; // as the picture's Path patch: 2 points wider than a curve
const SQUARE = STYLE.marker_size * 0.75; // a control point's square, in pixels (hollow: 3 px of rim)

/**
 * `knots`, or "uniform" where they do not exist (two consecutive points coincide), as Python's
 * usable_knots (figures/export.py; the arc length figure's too).
 */
export function usableKnots(points, knots, closed = false) {
  try {
    resolveKnots(points, knots, closed);
    return knots;
  } catch {
    return "uniform";
  }
}

/** Squares at data positions as one path: a square cap on each piece of length zero. */
class Squares extends Dots {
  constructor(panel, colour, size, layer) {
    super(panel, colour, { size, layer });
    this.element.setAttribute({ lineCap: "square" });
  }
}

/**
 * SVG path data drawn as it is, by the browser's SVG renderer: a <path d="…"> in the board's
 * SVG, mapped from the data's coordinates (y up) to the screen's with a transform.
 */
class PathData {
  constructor(panel, colour, layer) {
    this.panel = panel;
    this.node = document.createElementNS(SVG, "path");
    const attributes = { fill: "none", stroke: colour, "stroke-linecap": "round", "stroke-linejoin": "round", "vector-effect": "non-scaling-stroke", "aria-hidden": "true" };
    for (const [name, value] of Object.entries(attributes)) this.node.setAttribute(name, value);
    panel.board.renderer.layer[layer].append(this.node);
  }

  set(data) {
    if (this.node.getAttribute("d") !== data) this.node.setAttribute("d", data);
    const board = this.panel.board;
    const [ox, oy] = [board.origin.scrCoords[1], board.origin.scrCoords[2]];
    const transform = `matrix(${board.unitX} 0 0 ${-board.unitY} ${ox} ${oy})`;
    if (this.node.getAttribute("transform") !== transform) this.node.setAttribute("transform", transform);
    this.node.setAttribute("stroke-width", this.panel.scale * PATH_WIDTH);
  }
}

class Export extends PointsFigure {
  constructor(root, model) {
    super(root, model, "ExportApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.ends = this.choice(this.text("ends"), ENDS.map((kind) => [kind, this.text(kind)]), (ends) => this.change({ ends }));
    this.knots = this.choice(this.text("knots"), KNOT_KINDS.map((kind) => [kind, this.text(kind)]), (knots) => this.change({ knots }));
    this.digits = this.integerSlider(this.text("digits"), { min: 0, max: MAX_DIGITS }, (digits) => this.change({ digits }));

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: "", limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.path = new PathData(this.curvePanel, palette.curve, 2);
    this.polygons = line(this.curvePanel, palette["control polygon"], { width: STYLE.line_width - 2, layer: 3 });
    this.squares = new Squares(this.curvePanel, palette["control polygon"], SQUARE, 4);
    this.holes = new Squares(this.curvePanel, palette.background, SQUARE - 6, 5);
    this.sampled = line(this.curvePanel, palette.comparison, { width: STYLE.line_width - 2, dash: true, layer: 6 });
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.curvePanel.legend([
      { label: this.text("path"), colour: palette.curve },
      { label: this.text("control"), colour: palette["control polygon"] },
      { label: this.text("sampled"), colour: palette.comparison, dash: true },
      { label: this.text("points"), colour: palette.points, marker: true },
    ]);
    this.knotsNote = this.readout(this.text("knots note"));
    this.pathNote = this.readout(this.text("path data"));
    this.pathNote.output.setAttribute("translate", "no"); // SVG's own letters, not words
    this.rebuild();
    this.ready = true;
  }

  /** The path is mapped to the screen and the spline sampled by its pixels: a new size redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { segments: this.segments, path_data: this.pathData };
  }

  /** Everything that depends on the number of points or the limits, then a redraw. */
  rebuild() {
    const { limits } = this.state;
    this.limitPoints();
    this.curvePanel.setLimits(limits);
    this.redraw();
  }

  changed(name) {
    if (name === "points" || name === "limits") this.rebuild();
    else this.redraw();
  }

  /** A control changed the state: redraw, and tell the kernel at once. */
  change(values) {
    this.update(values);
    this.redraw();
    this.flush();
  }

  redraw() {
    this.drawing = true;
    const { points, point, ends, knots, digits } = this.state;
    const usable = usableKnots(points, knots, ends === "closed");
    const spline = naturalSpline(points, { ends, knots: usable });
    this.segments = bezierSegments(spline);
    this.pathData = svgPath(spline, digits);
    this.path.set(this.pathData);
    const corners = this.segments.flatMap((segment) => [...segment, [NaN, NaN]]);
    this.polygons.set(corners.map(([x]) => x), corners.map(([, y]) => y));
    const control = this.segments.flatMap((segment) => segment.slice(1, 3));
    this.squares.place(control);
    this.holes.place(control);
    this.sampled.set(...splinePath(spline, this.curvePanel.pixel));
    this.curvePanel.setTitle(this.text("curve panel", { count: spline.segments }));
    this.movable.place(points);
    this.movable.select(point);
    const note = usable === knots ? this.text(knots) : this.text("knots instead", { kind: this.text(knots) });
    this.knotsNote.show(note);
    this.pathNote.show(this.pathData);
    this.ends.set(ends);
    this.knots.set(knots);
    this.digits.show(digits);
    this.showPoint();
    this.render();
    this.drawing = false;
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const ExportApp = mountable(Export);
