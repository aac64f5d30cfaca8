// A piecewise Hermite curve, live (cubic_curves.figures.piecewise): P0 … Pn with tangents chosen
// by hand, an interior point's leaving tangent scaled or turned (G1 but not C1, or only C0),
// Q'(t) and Q''(t) across the joints, and which continuity each joint keeps.

import { APPS, STYLE } from "./constants.js";
import { COMPONENT_DASH, DERIVATIVE_SAMPLES, Figure, Joints, MovablePoints, arrows, clamp, line, mountable, splinePath, tipsOf } from "./figure.js";
import { HermiteSpline, derivativeSamples, jointJumps } from "./math.js";

const TANGENT_SCALE = STYLE.tangent_scale; // arrows at half their length
const { same: SAME } = APPS.PiecewiseHermiteApp.shared; // a jump or a turn this small is none
const MAX_LENGTH = 8; // the length slider's range, at least (as the old app's)

const degrees = (radians) => (radians * 180) / Math.PI;
const radians = (angle) => angle * (Math.PI / 180);
const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];

/** v turned by `turn` degrees and scaled by k. */
function turned([x, y], turn, k) {
  const [c, s] = [Math.cos(radians(turn)), Math.sin(radians(turn))];
  return [k * (c * x - s * y), k * (s * x + c * y)];
}

/** Do a and b point the same way (both non-zero)? As the Python app's same_direction. */
function sameDirection(a, b) {
  const size = Math.hypot(a[0], a[1]) * Math.hypot(b[0], b[1]);
  return size > 0 && Math.abs(cross(a, b)) <= SAME * size && dot(a, b) > 0;
}

/** A Q^(nu)(t) panel: the components, the joints dotted, limits kept while they fit. */
class Derivative {
  constructor(figure, { title, nu, colour }) {
    this.nu = nu;
    this.colour = colour;
    this.panel = figure.panel({ title, limits: [0, 1, -1, 1], x: figure.text("t"), y: "", grid: false });
    this.joints = new Joints(this.panel);
    this.zero = line(this.panel, STYLE.palette.frame, { width: 1, layer: 2 });
    this.lines = COMPONENT_DASH.map((dash) => line(this.panel, colour, { dash, layer: 5 }));
    this.range = null;
  }

  draw(spline) {
    const [t, values] = derivativeSamples(spline, this.nu, DERIVATIVE_SAMPLES[this.nu]);
    this.lines.forEach((curve, axis) => curve.set(t, values.map((v) => v[axis])));
    let [low, high] = [Infinity, -Infinity];
    for (const row of values) {
      for (const value of row) {
        if (value < low) low = value; // NaN (the gaps between segments) compares false
        if (value > high) high = value;
      }
    }
    // As plotting's DerivativeArtists.fit: new limits only when a line leaves them or fills
    // less than half of them, so small moves keep the frame still.
    const [bottom, top] = this.range ?? [Infinity, -Infinity];
    if (!(bottom <= low && high <= top) || high - low < 0.5 * (top - bottom)) {
      const margin = Math.max(0.15 * (high - low), 0.5);
      this.range = [low - margin, high + margin];
    }
    const [tmin, tmax] = spline.domain;
    this.panel.setLimits([tmin, tmax, ...this.range]);
    this.joints.set(spline.knots);
    this.zero.set([tmin, tmax], [0, 0]);
  }
}

class PiecewiseHermite extends Figure {
  constructor(root, model) {
    super(root, model, "PiecewiseHermiteApp");
    const palette = STYLE.palette;
    this.chooser = this.select(this.text("tangent"), [], (index) => this.choose(index));
    const angle = { min: -180, max: 180, step: 1, digits: 0 };
    this.angle = this.slider(this.text("angle"), angle, (value) => this.setPolar({ angle: value }));
    this.length = this.slider(this.text("length"), { min: 0, max: MAX_LENGTH, step: 0.05, digits: 2 }, (value) =>
      this.setPolar({ length: value }),
    );
    this.scale = this.slider(this.text("scale"), { min: 0.05, max: 3, step: 0.05, digits: 2 }, (scale) =>
      this.setLeaving(this.state.point, { scale }),
    );
    this.turn = this.slider(this.text("turn"), angle, (turn) => this.setLeaving(this.state.point, { turn }));
    this.continuity = this.readout(this.text("continuity"));

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.arrows = arrows(this.curvePanel, palette.tangent);
    this.leavingArrows = arrows(this.curvePanel, palette.tangent);
    const prefix = this.text("point prefix");
    const mark = this.text("leaving mark");
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => `${prefix}${i}`,
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    const tips = { handle: true, colour: palette.tangent, size: STYLE.marker_size / 2.5 };
    this.tips = new MovablePoints(this.curvePanel, {
      ...tips,
      names: (i) => `${prefix}${i}'`,
      onMove: (index, position, final) => this.moveTip(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.leavingTips = new MovablePoints(this.curvePanel, {
      ...tips,
      names: (i) => `${prefix}${i}'${mark}`,
      onMove: (index, position, final) => this.moveLeavingTip(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    const scale = this.number(TANGENT_SCALE);
    this.curvePanel.legend([
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("tangents", { scale }), colour: palette.tangent },
    ]);
    this.velocity = new Derivative(this, { title: this.text("velocity panel"), nu: 1, colour: palette.tangent });
    this.acceleration = new Derivative(this, { title: this.text("acceleration panel"), nu: 2, colour: palette["second derivative"] });
    for (const derivative of [this.velocity, this.acceleration]) {
      const primes = "'".repeat(derivative.nu);
      const entries = ["x", "y"].map((axis, k) => ({ label: this.text(axis + primes), colour: derivative.colour, dash: COMPONENT_DASH[k] }));
      derivative.panel.legend(entries);
    }
    this.rebuild();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curve sampled by them: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { jumps: this.jumps, c1: this.c1, g1: this.g1 };
  }

  /** The tangents leaving each point: `outgoing`, or the tangents themselves. */
  get leaving() {
    return this.state.outgoing ?? this.state.tangents;
  }

  /** Everything that depends on the number of points, the limits or the tangents from outside. */
  rebuild() {
    const { points, limits } = this.state;
    this.chooser.setOptions(points.map((_, i) => `${this.text("point prefix")}${i}'`));
    this.curvePanel.setLimits(limits);
    // What each point's leaving tangent is, relative to its arriving one: kept through a change
    // of the arriving tangent (a zero tangent has neither, so it keeps the last known).
    this.relative = this.state.tangents.map((arriving, i) => this.relation(arriving, this.leaving[i]) ?? { scale: 1, turn: 0 });
    this.redraw();
  }

  relation(arriving, leaving) {
    const size = Math.hypot(...arriving);
    if (size === 0) return null;
    return { scale: Math.hypot(...leaving) / size, turn: degrees(Math.atan2(cross(arriving, leaving), dot(arriving, leaving))) };
  }

  changed(name) {
    if (name === "points" || name === "limits" || name === "tangents" || name === "outgoing") this.rebuild();
    else this.redraw();
  }

  choose(index) {
    if (index === this.state.point) return;
    this.update({ point: index });
    this.redraw();
  }

  /** A point moved (dragged or by a key): clamped into the limits; it becomes the chosen one. */
  move(index, position, final) {
    const points = this.state.points.slice(); // rows are never changed in place, only replaced
    points[index] = clamp(position, this.state.limits);
    this.update({ points, point: index });
    this.redraw();
    if (final) this.flush();
  }

  /** The chosen tangent's angle or length from its slider. */
  setPolar({ angle, length }) {
    const index = this.state.point;
    const [x, y] = this.state.tangents[index];
    // A zero tangent has no angle of its own: the slider's (the last one set) is kept.
    const kept = Math.hypot(x, y) > 0 ? degrees(Math.atan2(y, x)) : Number(this.angle.input.value);
    const [a, r] = [angle ?? kept, length ?? Math.hypot(x, y)];
    this.setArriving(index, [r * Math.cos(radians(a)), r * Math.sin(radians(a))]);
  }

  /** A tangent's tip moved: the tangent is twice the arrow. */
  moveTip(index, position, final) {
    this.setArriving(index, this.tangentTo(index, position), final);
  }

  tangentTo(index, position) {
    const point = this.state.points[index];
    const [x, y] = clamp(position, this.state.limits);
    return [(x - point[0]) / TANGENT_SCALE, (y - point[1]) / TANGENT_SCALE];
  }

  /** The tangent arriving at P_index; the leaving one follows it with its scale and turn. */
  setArriving(index, tangent, final = false) {
    const tangents = this.state.tangents.slice();
    tangents[index] = tangent;
    const change = { tangents, point: index };
    if (this.state.outgoing !== null) {
      const outgoing = this.state.outgoing.slice();
      const end = index === 0 || index === tangents.length - 1; // one tangent only
      const { scale, turn } = this.relative[index];
      outgoing[index] = end ? tangent.slice() : turned(tangent, turn, scale);
      change.outgoing = outgoing;
    }
    this.update(change);
    this.redraw();
    if (final) this.flush();
  }

  /** The leaving tangent of an interior point, scaled and turned from the arriving one. */
  setLeaving(index, { scale, turn }) {
    const relative = { ...this.relative[index], ...(scale === undefined ? {} : { scale }), ...(turn === undefined ? {} : { turn }) };
    this.relative[index] = relative;
    const outgoing = (this.state.outgoing ?? this.state.tangents).slice();
    outgoing[index] = turned(this.state.tangents[index], relative.turn, relative.scale);
    this.update({ outgoing });
    this.redraw();
  }

  /** A leaving tangent's tip moved (shown where it differs from the arriving one). */
  moveLeavingTip(index, position, final) {
    const outgoing = this.leaving.slice();
    outgoing[index] = this.tangentTo(index, position);
    this.relative[index] = this.relation(this.state.tangents[index], outgoing[index]) ?? this.relative[index];
    this.update({ outgoing, point: index });
    this.redraw();
    if (final) this.flush();
  }

  redraw() {
    this.drawing = true;
    const { points, tangents, outgoing, point } = this.state;
    const leaving = this.leaving;
    const spline = new HermiteSpline(points, tangents, null, outgoing);
    this.curve.set(...splinePath(spline, this.curvePanel.pixel));
    const tips = tipsOf(points, tangents, TANGENT_SCALE);
    const leavingTips = tipsOf(points, leaving, TANGENT_SCALE);
    // A leaving tangent of its own at an interior point where it differs from the arriving one.
    const own = points.map((_, i) => i > 0 && i < points.length - 1 && leaving[i].some((v, axis) => v !== tangents[i][axis]));
    this.arrows.set(points, tips);
    this.leavingArrows.set(
      points.filter((_, i) => own[i]),
      leavingTips.filter((_, i) => own[i]),
    );
    this.movable.place(points);
    this.movable.select(point);
    this.tips.place(tips);
    this.leavingTips.place(leavingTips);
    this.leavingTips.points.forEach((handle, i) => shown(this.curvePanel, handle, own[i]));
    this.velocity.draw(spline);
    this.acceleration.draw(spline);
    this.judge(spline, leaving);
    this.showControls(point, own[point]);
    this.render();
    this.drawing = false;
  }

  /** Each joint's continuity from the jumps of Q' (numeric's joint_jumps) and the directions. */
  judge(spline, leaving) {
    const { points, tangents } = this.state;
    this.jumps = jointJumps(spline, 1);
    let size = 0;
    points.forEach((p, i) => {
      size = Math.max(size, Math.hypot(...tangents[i]), Math.hypot(...leaving[i]));
      if (i > 0) size = Math.max(size, Math.hypot(p[0] - points[i - 1][0], p[1] - points[i - 1][1]));
    });
    this.c1 = this.jumps.map((jump) => jump <= SAME * size);
    this.g1 = this.jumps.map((_, k) => sameDirection(tangents[k + 1], leaving[k + 1]));
    const prefix = this.text("point prefix");
    const verdicts = this.jumps.map((_, k) => {
      const name = `${prefix}${k + 1}`;
      if (this.c1[k]) return this.text(Math.hypot(...tangents[k + 1]) === 0 ? "C1 stop" : "C1", { name });
      return this.text(this.g1[k] ? "G1" : "C0", { name });
    });
    this.continuity.show(verdicts.length ? verdicts.join("; ") : this.text("no joints"));
  }

  /** The sliders show the chosen tangent; scale and turn apply to an interior point only. */
  showControls(point, own) {
    const [x, y] = this.state.tangents[point];
    const length = Math.hypot(x, y);
    this.chooser.set(point);
    this.length.limit(0, Math.max(MAX_LENGTH, Math.ceil(length)));
    this.length.show(length);
    if (length > 0) this.angle.show(degrees(Math.atan2(y, x)));
    const interior = point > 0 && point < this.state.points.length - 1;
    const { scale, turn } = own ? this.relative[point] : { scale: 1, turn: 0 };
    this.scale.show(scale);
    this.turn.show(turn);
    for (const slider of [this.scale, this.turn]) slider.input.disabled = !interior;
  }
}

/** Show or hide one movable handle: a hidden one is neither drawn nor in the Tab order. */
function shown(panel, handle, visible) {
  if (handle.visProp.visible === visible) return;
  handle.setAttribute({ visible });
  handle.rendNode.setAttribute("tabindex", visible ? "0" : "-1");
  handle.rendNode.setAttribute("aria-hidden", visible ? "false" : "true");
  panel.touch(handle);
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const PiecewiseHermiteApp = mountable(PiecewiseHermite);
