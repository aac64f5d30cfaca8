// Curvature, live (cubic_curves.figures.curvature): the curve with its curvature comb (teeth
// along the normal, scale · κ long, their tips joined), the tangents natural, Catmull-Rom or
// chosen by hand, and Q'(t), Q''(t), κ(t) across the joints with the largest jump at a joint.

import { APPS, STYLE } from "./constants.js";
import { Derivative, Joints, MovablePoints, PointsFigure, arrows, fitted, line, mountable, splinePath, tipsOf } from "./figure.js";
import { HermiteSpline, catmullRomTangents, curvature, curvatureComb, derivativeSamples, jointJumps, naturalTangents, nextDown } from "./math.js";

const TANGENT_SCALE = STYLE.tangent_scale; // arrows at half their length
const { tangents: TANGENTS, scale_range: SCALES, jumps: JUMPS } = APPS.CurvatureApp.shared;
const SCALE_RANGE = { min: SCALES[0], max: SCALES[1], step: 0.05, digits: 2 }; // the trait scale's limits
const SAMPLES = STYLE.samples_per_segment; // per segment, for the comb's tips and κ(t), as plotting's
const TEETH_EVERY = 4; // a tooth at every 4th sample: 16 per segment, as plotting's comb
const MOST_SAMPLES = 6000; // fewer per segment on long curves, so that a frame stays short
const CURVATURE = STYLE.palette["second derivative"]; // κ N is the part of Q'' across the curve

const norm = (vector) => Math.hypot(...vector);

/** The largest of the finite values, 0 if there is none (numpy's nanmax with initial 0). */
function largest(values) {
  let most = 0;
  for (const value of values) if (value > most) most = value; // NaN compares false
  return most;
}

class Curvature extends PointsFigure {
  constructor(root, model) {
    super(root, model, "CurvatureApp");
    const palette = STYLE.palette;
    this.pointControls();
    const kinds = TANGENTS.map((kind) => [kind, this.text(kind)]);
    this.kind = this.choice(this.text("tangents"), kinds, (tangents) => this.change({ tangents }));
    this.scaleSlider = this.slider(this.text("scale"), SCALE_RANGE, (scale) => this.change({ scale }));

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.teeth = line(this.curvePanel, CURVATURE, { width: 1.5, layer: 2 });
    this.tips = line(this.curvePanel, CURVATURE, { width: STYLE.line_width - 2, layer: 2 });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.arrows = arrows(this.curvePanel, palette.tangent, { names: (i) => `${this.name(i)}'` });
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });

    this.velocity = new Derivative(this, { title: this.text("velocity panel"), nu: 1, colour: palette.tangent });
    this.acceleration = new Derivative(this, { title: this.text("acceleration panel"), nu: 2, colour: palette["second derivative"] });
    this.kappaPanel = this.panel({ title: this.text("curvature panel"), limits: [0, 1, -1, 1], x: this.text("t"), y: "", grid: false });
    this.joints = new Joints(this.kappaPanel);
    this.zero = line(this.kappaPanel, palette.frame, { width: 1, layer: 2 });
    this.kappa = line(this.kappaPanel, CURVATURE, { layer: 5 });
    this.kappaRange = null;
    const legends = [
      [this.velocity.panel, ["x'", "y'"], palette.tangent],
      [this.acceleration.panel, ["x''", "y''"], palette["second derivative"]],
    ];
    for (const [panel, names, colour] of legends) {
      panel.legend(names.map((name, axis) => ({ label: this.text(name), colour, dash: axis === 1 })));
    }
    this.kappaPanel.legend([{ label: this.text("kappa"), colour: CURVATURE }]);
    const notes = [this.velocity.panel, this.acceleration.panel, this.kappaPanel];
    this.jumpNotes = Object.fromEntries(JUMPS.map((name, k) => [name, this.readout(this.text(`${name} jump`), { panel: notes[k] })]));
    this.rebuild();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curve sampled by them: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { tangent_vectors: this.tangents, curvature: this.atJoints, jumps: this.jumps };
  }

  /** Everything that depends on the number of points or the limits, then a redraw. */
  rebuild() {
    const { limits } = this.state;
    const palette = STYLE.palette;
    this.limitPoints();
    this.curvePanel.setLimits(limits);
    this.legend();
    this.kappaRange = null;
    this.redraw();
  }

  /** The curve panel's legend: it names the comb's tooth length, which the slider changes. */
  legend() {
    const palette = STYLE.palette;
    this.curvePanel.legend([
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("tangent arrows", { scale: this.number(TANGENT_SCALE) }), colour: palette.tangent },
      { label: this.text("comb", { scale: this.number(this.state.scale, 2) }), colour: CURVATURE },
    ]);
  }

  changed(name) {
    if (name === "points" || name === "limits") return this.rebuild();
    if (name === "scale") this.legend();
    this.redraw();
  }

  /** A control changed the state: redraw, and tell the kernel at once. */
  change(values) {
    this.update(values);
    if ("scale" in values) this.legend();
    this.redraw();
    this.flush();
  }

  /** The tangents of the chosen kind, as the Python app's spline_of. */
  tangentsOf(points) {
    const kind = this.state.tangents;
    if (kind === "natural") return naturalTangents(points);
    if (kind === "Catmull-Rom") return catmullRomTangents(points);
    return this.state.hand_tangents;
  }

  redraw() {
    this.drawing = true;
    const { points, point, tangents: kind, scale } = this.state;
    this.tangents = this.tangentsOf(points);
    const spline = new HermiteSpline(points, this.tangents);
    this.curve.set(...splinePath(spline, this.curvePanel.pixel));
    this.arrows.set(points, tipsOf(points, this.tangents, TANGENT_SCALE));
    this.movable.place(points);
    this.movable.select(point);
    const perSegment = Math.max(8, Math.min(SAMPLES, Math.floor(MOST_SAMPLES / spline.segments)));
    const [t] = derivativeSamples(spline, 0, perSegment); // segment by segment, NaN between
    this.drawComb(spline, t, scale);
    this.drawCurvature(spline, t);
    this.velocity.draw(spline);
    this.acceleration.draw(spline);
    this.measureJoints(spline);
    for (const name of JUMPS) this.jumpNotes[name].show(this.number(this.jumps[name][0], 1, { exponential: true }));
    this.kind.set(kind);
    this.scaleSlider.show(scale);
    this.showPoint();
    this.render();
    this.drawing = false;
  }

  /** The teeth from the curve along the normal, scale · κ long, and the line through their tips. */
  drawComb(spline, t, scale) {
    const [tipX, tipY, toothX, toothY] = [[], [], [], []];
    let sample = 0;
    for (const time of t) {
      if (Number.isNaN(time)) {
        tipX.push(NaN); // the tips' line breaks at the joints: a jump in κ shows as a step
        tipY.push(NaN);
        sample = 0;
        continue;
      }
      const [base, tip] = curvatureComb(spline, time, scale);
      tipX.push(tip[0]);
      tipY.push(tip[1]);
      if (sample++ % TEETH_EVERY === 0 && Number.isFinite(tip[0]) && Number.isFinite(tip[1])) {
        toothX.push(base[0], tip[0], NaN);
        toothY.push(base[1], tip[1], NaN);
      }
    }
    this.tips.set(tipX, tipY);
    this.teeth.set(toothX, toothY);
  }

  /** κ(t) across the joints, its limits kept while it fits them. */
  drawCurvature(spline, t) {
    const kappa = t.map((time) => (Number.isNaN(time) ? NaN : curvature(spline, time)));
    this.kappa.set(t, kappa);
    this.kappaRange = fitted(this.kappaRange, kappa);
    const [tmin, tmax] = spline.domain;
    this.kappaPanel.setLimits([tmin, tmax, ...this.kappaRange]);
    this.joints.set(spline.knots);
    this.zero.set([tmin, tmax], [0, 0]);
  }

  /** κ just before and at each joint, and the largest jump of Q', Q'', κ there with their sizes. */
  measureJoints(spline) {
    const after = spline.knots.slice(1, -1);
    const before = after.map(nextDown); // the left limit, as numeric.joint_jumps takes it
    this.jumps = {};
    for (const [name, nu] of [
      ["Q'", 1],
      ["Q''", 2],
    ]) {
      const sizes = [...before, ...after].map((time) => norm(spline.at(time, nu)));
      this.jumps[name] = [largest(jointJumps(spline, nu)), largest(sizes)];
    }
    this.atJoints = after.map((time, k) => [curvature(spline, before[k]), curvature(spline, time)]);
    const jumps = this.atJoints.map(([left, right]) => Math.abs(right - left));
    this.jumps.curvature = [largest(jumps), largest(this.atJoints.flat().map(Math.abs))];
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const CurvatureApp = mountable(Curvature);
