// One Hermite segment, live (cubic_curves.figures.hermite): the segment from P0 to P1 with its
// tangents P0', P1' and the point Q(u); the four basis functions (the entries of U M) at u.

import { APPS, STYLE } from "./constants.js";
import { Figure, Functions, Marker, MovablePoints, arrows, clamp, line, mountable, polar, splinePath, tangentFromTip, tipsOf } from "./figure.js";
import { HermiteSpline } from "./math.js";

const TANGENT_SCALE = STYLE.tangent_scale; // arrows at half their length
const { max_angle: MAX_ANGLE, max_length: MAX_LENGTH } = APPS.HermiteSegmentApp.shared; // degrees; a tip stops there
const BASIS_SAMPLES = STYLE.basis_samples; // as plotting's basis figures
// U M itself: the segment of the unit "points" and "tangents" of 4-D (as plotting's
// hermite_basis_functions asks numeric), so M is never written out here.
const IDENTITY = [0, 1, 2, 3].map((k) => [0, 1, 2, 3].map((j) => (j === k ? 1 : 0)));
const BASIS = new HermiteSpline(IDENTITY.slice(0, 2), IDENTITY.slice(2));

class HermiteSegment extends Figure {
  constructor(root, model) {
    super(root, model, "HermiteSegmentApp");
    const palette = STYLE.palette;
    const prefix = this.text("point prefix");
    this.names = [0, 1].map((i) => `${prefix}${i}`);
    this.tangentNames = this.names.map((name) => `${name}'`);
    const angle = { min: -MAX_ANGLE, max: MAX_ANGLE, step: 1, digits: 0 };
    const length = { min: 0, max: MAX_LENGTH, step: 0.1, digits: 1 };
    this.angleSliders = [];
    this.lengthSliders = [];
    for (const end of [0, 1]) {
      const name = this.tangentNames[end];
      this.angleSliders.push(this.slider(this.text("angle", { name }), angle, (value) => this.setTangent(end, { angle: value })));
      this.lengthSliders.push(this.slider(this.text("length", { name }), length, (value) => this.setTangent(end, { length: value })));
    }
    this.uSlider = this.slider(this.text("u"), { min: 0, max: 1, step: 0.01, digits: 2 }, (u) => this.setU(u));
    this.sum = this.readout(this.text("sum"));

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.arrows = arrows(this.curvePanel, palette.tangent);
    this.marker = new Marker(this.curvePanel, palette["moving point"], { size: STYLE.marker_size * 0.75 });
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.names[i],
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.tips = new MovablePoints(this.curvePanel, {
      names: (i) => this.tangentNames[i],
      handle: true,
      colour: palette.tangent,
      size: STYLE.marker_size / 2.5,
      onMove: (index, position, final) => this.moveTip(index, position, final),
    });
    const scale = this.number(TANGENT_SCALE);
    this.curvePanel.legend([
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("tangents", { scale }), colour: palette.tangent },
      { label: this.text("position"), colour: palette["moving point"], marker: true },
    ]);

    // The basis does not change: sampled once, its frame as plotting's basis figures.
    this.us = Array.from({ length: BASIS_SAMPLES }, (_, k) => k / (BASIS_SAMPLES - 1));
    this.basisValues = this.us.map((u) => BASIS.at(u));
    const values = this.basisValues.flat();
    const [low, high] = [Math.min(0, ...values), Math.max(1, ...values)];
    const frame = [-0.02, 1.02, low - 0.05 * (high - low), high + 0.15 * (high - low)];
    this.basisPanel = this.panel({ title: this.text("basis panel"), limits: frame, x: this.text("u"), y: "" });
    line(this.basisPanel, palette.frame, { width: 1, layer: 2 }).set([frame[0], frame[1]], [0, 0]);
    this.functions = new Functions(this.basisPanel);
    // u as a handle on the basis panel's axis too: dragged along it, or moved by keys.
    this.uHandle = new MovablePoints(this.basisPanel, {
      names: () => this.text("u"),
      handle: true,
      colour: palette["moving point"],
      step: 0.01,
      bigStep: 0.1,
      onMove: (_, [u], final) => this.setU(Math.min(Math.max(u, 0), 1), final),
    });
    this.basisPanel.legend(
      [...this.names, ...this.tangentNames].map((name, i) => ({
        label: this.text("weight of", { name }),
        colour: this.functions.colour(i),
      })),
    );
    this.redraw();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curve sampled by them: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { tangents: this.tangents, position: this.position, weights: this.weights };
  }

  changed(name) {
    if (name === "limits") this.curvePanel.setLimits(this.state.limits);
    this.redraw();
  }

  choose(index) {
    if (index === this.state.point) return;
    this.update({ point: index });
    this.redraw();
  }

  /** P0 or P1 moved (dragged or by a key): clamped into the limits. */
  move(index, position, final) {
    const points = this.state.points.slice(); // rows are never changed in place, only replaced
    points[index] = clamp(position, this.state.limits);
    this.update({ points, point: index });
    this.redraw();
    if (final) this.flush();
  }

  /** A tangent's tip moved: the tangent is twice the arrow (at most MAX_LENGTH long). */
  moveTip(end, position, final) {
    const point = this.state.points[end];
    const tip = clamp(position, this.state.limits);
    this.setTangent(end, tangentFromTip(point, tip, TANGENT_SCALE, MAX_LENGTH, MAX_ANGLE), final);
  }

  setU(u, final = false) {
    this.update({ u });
    this.redraw();
    if (final) this.flush();
  }

  /** New angle and/or length of P0' or P1' (a slider, or a dragged tip). */
  setTangent(end, { angle, length }, final = false) {
    const angles = this.state.angles.slice();
    const lengths = this.state.lengths.slice();
    if (angle !== undefined) angles[end] = angle;
    if (length !== undefined) lengths[end] = length;
    this.update({ angles, lengths });
    this.redraw();
    if (final) this.flush();
  }

  redraw() {
    this.drawing = true;
    const { points, angles, lengths, u } = this.state;
    this.tangents = polar(angles.map((angle, i) => [angle, lengths[i]])); // P0', P1'
    const spline = new HermiteSpline(points, this.tangents);
    this.curve.set(...splinePath(spline, this.curvePanel.pixel));
    const tips = tipsOf(points, this.tangents, TANGENT_SCALE);
    this.arrows.set(points, tips);
    this.movable.place(points);
    this.tips.place(tips);
    this.position = spline.at(u);
    this.marker.place(this.position);
    this.weights = BASIS.at(u);
    this.functions.draw(this.us, this.basisValues, u, this.weights);
    this.uHandle.place([[u, this.basisPanel.limits[2]]]);
    for (const end of [0, 1]) {
      this.angleSliders[end].show(angles[end]);
      this.lengthSliders[end].show(lengths[end]);
    }
    this.uSlider.show(u);
    this.sum.show(this.weightedSum());
    this.render();
    this.drawing = false;
  }

  /** "0.784 P0 + 0.216 P1 + 0.147 P0' − 0.063 P1' = (1.3, 0.5)": U M G as the lecture reads it. */
  weightedSum() {
    const terms = [...this.names, ...this.tangentNames].map((name, i) => {
      const weight = this.weights[i];
      const sign = i === 0 ? (weight < 0 ? "\u2212" : "") : weight < 0 ? " \u2212 " : " + ";
      return `${sign}${this.number(Math.abs(weight), 3)} ${name}`;
    });
    const [x, y] = this.position.map((value) => this.number(value, 2));
    const separator = this.words.decimal === "," ? "; " : ", "; // (1,30; 0,50) beside decimal commas
    return `${terms.join("")} = (${x}${separator}${y})`;
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const HermiteSegmentApp = mountable(HermiteSegment);
