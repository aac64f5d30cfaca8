// The natural spline, live (cubic_curves.figures.natural): the curve with its points and
// tangents, Q''(t) across the joints, and an optional dashed curve with hand-chosen tangents.

import { STYLE } from "./constants.js";
import { COMPONENT_DASH, Joints, MovablePoints, PointsFigure, arrows, line, mountable, splinePath, tipsOf } from "./figure.js";
import { HermiteSpline, derivativeSamples, naturalTangents } from "./math.js";

const TANGENT_SCALE = STYLE.tangent_scale; // arrows at half their length

class NaturalSpline extends PointsFigure {
  constructor(root, model) {
    super(root, model, "NaturalSplineApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.compare = this.checkbox(this.text("compare"), (shown) => {
      this.update({ show_comparison: shown });
      this.redraw();
    });

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.handCurve = line(this.curvePanel, palette.comparison, { dash: true, layer: 4 });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.arrows = arrows(this.curvePanel, palette.tangent, { names: (i) => `${this.name(i)}'` });
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });

    const second = { title: this.text("acceleration panel"), limits: [0, 1, -1, 1], x: this.text("t"), y: "", grid: false };
    this.accelerationPanel = this.panel(second);
    this.joints = new Joints(this.accelerationPanel);
    this.zero = line(this.accelerationPanel, palette.frame, { width: 1, layer: 2 });
    this.hand = COMPONENT_DASH.map((dash) => line(this.accelerationPanel, palette.comparison, { dash, layer: 4 }));
    this.acceleration = COMPONENT_DASH.map((dash) => line(this.accelerationPanel, palette["second derivative"], { dash, layer: 5 }));
    this.rebuild();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curve sampled by them: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { tangents: this.tangents };
  }

  /** Everything that depends on the number of points or the limits, then a redraw. */
  rebuild() {
    const { points, limits, compare_tangents: hand } = this.state;
    const palette = STYLE.palette;
    this.limitPoints();
    this.compare.show(hand !== null);
    this.curvePanel.setLimits(limits);
    const scale = this.number(TANGENT_SCALE);
    this.curvePanel.legend([
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("tangents", { scale }), colour: palette.tangent },
      ...(hand === null ? [] : [{ label: this.text("hand-chosen"), colour: palette.comparison, dash: true }]),
    ]);
    const second = palette["second derivative"];
    this.accelerationPanel.legend([
      { label: this.text("x''"), colour: second },
      { label: this.text("y''"), colour: second, dash: true },
      ...(hand === null
        ? []
        : [
            { label: this.text("x'' hand"), colour: palette.comparison },
            { label: this.text("y'' hand"), colour: palette.comparison, dash: true },
          ]),
    ]);
    this.yRange = null;
    this.redraw();
  }

  changed(name) {
    if (name === "points" || name === "limits" || name === "compare_tangents") this.rebuild();
    else this.redraw();
  }

  redraw() {
    this.drawing = true;
    const { points, point, compare_tangents: hand, show_comparison: shown } = this.state;
    const pixel = this.curvePanel.pixel;
    this.tangents = naturalTangents(points);
    const spline = new HermiteSpline(points, this.tangents);
    this.curve.set(...splinePath(spline, pixel));
    this.arrows.set(points, tipsOf(points, this.tangents, TANGENT_SCALE));
    this.movable.place(points);
    this.movable.select(point);
    const handSpline = hand === null ? null : new HermiteSpline(points, hand);
    const drawHand = handSpline !== null && shown;
    if (drawHand) this.handCurve.set(...splinePath(handSpline, pixel));
    this.handCurve.show(drawHand);
    this.drawAcceleration(spline, drawHand ? handSpline : null);
    this.compare.set(shown);
    this.showPoint();
    this.render();
    this.drawing = false;
  }

  /** Q''(t) of the spline (and of the comparison), the joints dotted, limits kept if they fit. */
  drawAcceleration(spline, handSpline) {
    // Q'' of a cubic is linear on each segment: its two ends draw it exactly.
    const [t, values] = derivativeSamples(spline, 2, 2);
    const shown = [values];
    this.acceleration.forEach((curve, axis) => curve.set(t, values.map((v) => v[axis])));
    if (handSpline !== null) {
      const [handT, handValues] = derivativeSamples(handSpline, 2, 2);
      this.hand.forEach((curve, axis) => curve.set(handT, handValues.map((v) => v[axis])));
      shown.push(handValues);
    }
    for (const curve of this.hand) curve.show(handSpline !== null);
    let [low, high] = [Infinity, -Infinity];
    for (const rows of shown) {
      for (const row of rows) {
        for (const value of row) {
          if (value < low) low = value; // NaN (the gaps between segments) compares false
          if (value > high) high = value;
        }
      }
    }
    if (low > high) [low, high] = [-1, 1];
    // As plotting's DerivativeArtists.fit: new limits only when a line leaves them or fills
    // less than half of them, so small moves keep the frame still.
    const [bottom, top] = this.yRange ?? [Infinity, -Infinity];
    if (!(bottom <= low && high <= top) || high - low < 0.5 * (top - bottom)) {
      const margin = Math.max(0.15 * (high - low), 0.5);
      this.yRange = [low - margin, high + margin];
    }
    const [ymin, ymax] = this.yRange;
    const [tmin, tmax] = spline.domain;
    this.accelerationPanel.setLimits([tmin, tmax, ymin, ymax]);
    this.joints.set(spline.knots);
    this.zero.set([tmin, tmax], [0, 0]);
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const NaturalSplineApp = mountable(NaturalSpline);

// The end conditions (notebook 07) are the natural topic too: their own module, loaded from here.
export { EndConditionsApp } from "./end_conditions.js";
