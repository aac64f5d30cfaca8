// Bézier curves, live (cubic_curves.figures.bezier): BezierApp, a curve of any degree in its
// convex hull with Q(u), the hodograph's direction Q'(u) and the control polygon of the curve
// with its degree elevated; BezierAsHermiteApp, a cubic curve with its Hermite twin dashed on
// top. ControlFigure (control points that move) and bezierPath serve de_casteljau.js too.

import { APPS, STYLE } from "./constants.js";
import { Dots, Label, Marker, MovablePoints, PointsFigure, arrows, line, mountable, splinePath, tipsOf } from "./figure.js";
import { HermiteSpline, bezier, bezierDerivative, bezierToHermite, convexHull, elevateBezier } from "./math.js";

const { elevate_max: ELEVATE_MAX } = APPS.BezierApp.shared; // the slider's end
// The twin's arrows at a third (the one at B0 ends at B1); the curves compared at u = k / 100.
const { tangent_scale: TANGENT_SCALE, distance_steps: DISTANCE_STEPS } = APPS.BezierAsHermiteApp.shared;
const PIXELS_PER_PIECE = 3; // a drawn curve is straight over at most this many pixels (splinePath's)
const POINT = 96 / 72; // CSS pixels per typographic point (pt), matplotlib's unit of line widths
// As plotting's Bézier figures: the curve a point thicker than other lines, the control polygon a
// point thinner, the convex hull shaded at 0.3 with an edge of 2 pt.
export const CURVE_WIDTH = STYLE.line_width + POINT;
export const POLYGON_WIDTH = STYLE.line_width - POINT;
const HULL = { width: 2 * POINT, opacity: 0.3 };

/**
 * A Bézier curve's samples for line.set, as fine as the screen: about one piece per
 * PIXELS_PER_PIECE pixels of its control polygon (at least as long as the curve), at most
 * STYLE.samples_per_segment per degree. Returns [xs, ys], from P0 to Pn exactly.
 */
export function bezierPath(control, pixel) {
  const n = control.length - 1;
  let length = 0;
  for (let i = 1; i <= n; i++) length += Math.hypot(control[i][0] - control[i - 1][0], control[i][1] - control[i - 1][1]);
  const pieces = Math.min(STYLE.samples_per_segment * n, Math.max(1, Math.ceil(length / (PIXELS_PER_PIECE * pixel))));
  const xs = [];
  const ys = [];
  for (let k = 0; k <= pieces; k++) {
    const [x, y] = bezier(control, k / pieces);
    xs.push(x);
    ys.push(y);
  }
  return [xs, ys];
}

/** The x and y arrays of points, for line.set (`closed`: back to the first). */
export function through(points, closed = false) {
  const path = closed && points.length ? [...points, points[0]] : points;
  return [path.map((p) => p[0]), path.map((p) => p[1])];
}

/**
 * A figure of control points that move: the state's `control`, `point` (the one the x and y
 * sliders move) and `limits`, as figures.bezier.ControlFigure. A subclass calls
 * pointControls() where the controls go, and may say how many of the points move (movableCount).
 */
export class ControlFigure extends PointsFigure {
  constructor(root, model, app) {
    super(root, model, app, { key: "control" });
  }

  /** A control (u, a checkbox, …) changed the state: redraw. */
  change(values) {
    this.update(values);
    this.redraw();
  }

  /** Arrows, names and curves are sized in pixels: a new width redraws. */
  resized() {
    if (this.ready && !this.drawing) this.redraw();
  }
}

// ------------------------------------------------------------------------- BezierApp

class Bezier extends ControlFigure {
  constructor(root, model) {
    super(root, model, "BezierApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.degree = this.integerSlider(this.text("degree"), { min: 1, max: 1 }, (degree) => this.setDegree(degree));
    this.u = this.slider(this.text("u"), { min: 0, max: 1, step: 0.01, digits: 2 }, (u) => this.change({ u }));
    this.tangent = this.checkbox(this.text("tangent"), (shown) => this.change({ show_tangent: shown }));
    const elevation = { min: 0, max: ELEVATE_MAX };
    this.elevate = this.integerSlider(this.text("elevate"), elevation, (elevate) => this.change({ elevate }));

    const { limits } = this.state;
    const labels = { x: this.text("x"), y: this.text("y") };
    this.curvePanel = this.panel({ title: "", limits, equal: true, ...labels });
    this.hullArea = line(this.curvePanel, palette["convex hull"], { ...HULL, fill: true, layer: 1 });
    this.polygon = line(this.curvePanel, palette["control polygon"], { width: POLYGON_WIDTH, layer: 2 });
    this.elevatedPolygon = line(this.curvePanel, palette.comparison, { width: POLYGON_WIDTH - POINT, dash: true, layer: 3 });
    this.elevatedDots = new Dots(this.curvePanel, palette.comparison, { size: STYLE.marker_size * 0.4, layer: 3 });
    this.curve = line(this.curvePanel, palette.curve, { width: CURVE_WIDTH, layer: 4 });
    this.arrow = arrows(this.curvePanel, palette.tangent);
    this.arrowName = new Label(this.curvePanel, this.text("derivative name"));
    this.marker = new Marker(this.curvePanel, palette["moving point"]);
    this.handles = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      handle: true, // control points: not points of the curve (but its two ends)
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.rebuild();
    this.ready = true;
  }

  get movableCount() {
    return this.state.degree + 1;
  }

  computed() {
    return { position: this.position, hull: this.hull, derivative: this.derivative, elevated: this.elevated };
  }

  /** What depends on the number of control points, the degree or the limits; then a redraw. */
  rebuild() {
    const { control, degree, limits } = this.state;
    this.degree.limit(1, control.length - 1);
    this.limitPoints();
    this.curvePanel.setLimits(limits);
    this.curvePanel.setTitle(this.text("curve panel", { n: degree }));
    this.legendShown = null;
    this.redraw();
  }

  changed(name) {
    if (name === "control" || name === "degree" || name === "limits") this.rebuild();
    else this.redraw();
  }

  /** A new degree: the chosen point stays one of the curve's (as the Python app's). */
  setDegree(degree) {
    if (degree === this.state.degree) return;
    this.update({ degree, point: Math.min(this.state.point, degree) });
    this.rebuild();
  }

  legend() {
    const { degree, show_tangent: shown, elevate } = this.state;
    const key = JSON.stringify([degree, shown, elevate]);
    if (key === this.legendShown) return; // the same entries: nothing rewritten during a drag
    this.legendShown = key;
    const palette = STYLE.palette;
    this.curvePanel.legend([
      { label: this.text("convex hull"), colour: palette["convex hull"] },
      { label: this.text("control polygon"), colour: palette["control polygon"] },
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("control points"), colour: palette.points, marker: true },
      { label: this.text("position"), colour: palette["moving point"], marker: true },
      ...(shown ? [{ label: this.text("derivative", { n: degree }), colour: palette.tangent }] : []),
      ...(elevate ? [{ label: this.text("elevated", { m: degree + elevate }), colour: palette.comparison, dash: true }] : []),
    ]);
  }

  redraw() {
    this.drawing = true;
    const { control, degree, u, point, show_tangent: shown, elevate } = this.state;
    const curve = control.slice(0, degree + 1);
    this.position = bezier(curve, u);
    const hodograph = bezierDerivative(curve); // degree 1: one point, the constant Q'
    this.derivative = hodograph.length === 1 ? hodograph[0].slice() : bezier(hodograph, u);
    this.hull = convexHull(curve);
    this.elevated = elevateBezier(curve, elevate);

    this.hullArea.set(...through(this.hull, true));
    this.polygon.set(...through(curve));
    this.curve.set(...bezierPath(curve, this.curvePanel.pixel));
    this.marker.place(this.position);
    const tip = this.position.map((value, axis) => value + this.derivative[axis] / degree);
    this.arrow.set(shown ? [this.position] : [], shown ? [tip] : []);
    this.arrowName.show(shown);
    if (shown) this.arrowName.place(tip);
    this.elevatedPolygon.show(elevate > 0);
    this.elevatedDots.show(elevate > 0);
    if (elevate > 0) {
      this.elevatedPolygon.set(...through(this.elevated));
      this.elevatedDots.place(this.elevated);
    }
    this.handles.place(curve);
    this.handles.select(point);
    this.legend();
    this.showPoint();
    this.degree.show(degree);
    this.u.show(u);
    this.tangent.set(shown);
    this.elevate.show(elevate);
    this.render();
    this.drawing = false;
  }
}

// ----------------------------------------------------------------- BezierAsHermiteApp

class BezierAsHermite extends ControlFigure {
  constructor(root, model) {
    super(root, model, "BezierAsHermiteApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.distanceShown = this.readout(this.text("distance"));
    this.geometryShown = this.readout(this.text("geometry"));
    const labels = { x: this.text("x"), y: this.text("y") };
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits: this.state.limits, equal: true, ...labels });
    this.polygon = line(this.curvePanel, palette["control polygon"], { width: POLYGON_WIDTH, layer: 2 });
    this.curve = line(this.curvePanel, palette.curve, { width: CURVE_WIDTH, layer: 3 });
    this.twin = line(this.curvePanel, palette.comparison, { dash: true, layer: 4 });
    this.arrows = arrows(this.curvePanel, palette.tangent);
    this.tangentNames = ["start tangent", "end tangent"].map((key) => new Label(this.curvePanel, this.text(key)));
    const same = (i, end) => this.text("same point", { bezier: this.name(i), hermite: this.text(end) });
    this.handles = new MovablePoints(this.curvePanel, {
      names: (i) => (i === 0 ? same(0, "start") : i === 3 ? same(3, "end") : this.name(i)),
      handle: true,
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.curvePanel.legend([
      { label: this.text("control polygon"), colour: palette["control polygon"] },
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("control points"), colour: palette.points, marker: true },
      { label: this.text("twin"), colour: palette.comparison, dash: true },
      { label: this.text("tangents", { scale: "1/3" }), colour: palette.tangent },
    ]);
    this.rebuild();
    this.ready = true;
  }

  computed() {
    return { geometry: this.geometry, distance: this.distance };
  }

  rebuild() {
    this.limitPoints();
    this.curvePanel.setLimits(this.state.limits);
    this.redraw();
  }

  changed(name) {
    if (name === "limits") this.rebuild();
    else this.redraw();
  }

  /** The largest distance between the curve and its twin at u = k / 100, as Python's. */
  largestDistance(twin) {
    const { control } = this.state;
    let largest = 0;
    for (let k = 0; k <= DISTANCE_STEPS; k++) {
      const u = k / DISTANCE_STEPS;
      const [b, h] = [bezier(control, u), twin.onSegment(0, u)];
      largest = Math.max(largest, Math.hypot(b[0] - h[0], b[1] - h[1]));
    }
    return largest;
  }

  redraw() {
    this.drawing = true;
    const { control } = this.state;
    const pixel = this.curvePanel.pixel;
    this.geometry = bezierToHermite(control);
    const [p0, p1, t0, t1] = this.geometry;
    const twin = new HermiteSpline([p0, p1], [t0, t1]);
    this.distance = this.largestDistance(twin);
    this.polygon.set(...through(control));
    this.curve.set(...bezierPath(control, pixel));
    this.twin.set(...splinePath(twin, pixel));
    const tips = tipsOf([p0, p1], this.geometry.slice(2, 4), TANGENT_SCALE);
    this.arrows.set([p0, p1], tips);
    [p0, p1].forEach((p, i) => this.tangentNames[i].place(p.map((value, axis) => (value + tips[i][axis]) / 2)));
    this.handles.place(control);
    this.handles.select(this.state.point);
    this.showPoint();
    this.distanceShown.show(this.number(this.distance, 1, { exponential: true }));
    const pair = ([x, y]) => this.text("pair", { x: this.number(x), y: this.number(y) });
    this.geometryShown.show(this.geometry.map(pair).join(this.text("separator")));
    this.render();
    this.drawing = false;
  }
}

/** The apps as the loaders call them: mount in `root`, driven by `model`. */
export const BezierApp = mountable(Bezier);
export const BezierAsHermiteApp = mountable(BezierAsHermite);
