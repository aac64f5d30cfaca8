// Arc length, live (cubic_curves.figures.arc_length): a natural spline with dots at equal steps
// of t and dots at equal lengths along it, the speed |Q'(t)| and the length s(t) against t with
// both sets of dots on them, and the curve's total length.

import { APPS, KNOT_KINDS, STYLE } from "./constants.js";
import { Dots, Joints, MovablePoints, PointsFigure, fitted, line, mountable, splinePath } from "./figure.js";
import { usableKnots } from "./export.js";
import { ArcLength, derivativeSamples, naturalSpline } from "./math.js";

const [MIN_COUNT, MAX_COUNT] = APPS.ArcLengthApp.shared.count_range; // the trait `count`
const COUNT_RANGE = { min: MIN_COUNT, max: MAX_COUNT };
const SAMPLES = 32; // per segment, for the speed and the length against t
const DOT = STYLE.marker_size * 0.6; // a dot's diameter in pixels (knots' dots, notebook 08)
const RING = DOT + 10; // the rings around the dots at equal lengths, 2.5 px wide
const EQUAL_T = STYLE.palette.curve;
const EQUAL_LENGTH = STYLE.palette["moving point"];

/** `count` values from `low` to `high` in equal steps, as numpy.linspace (the last one exact). */
function linspace(low, high, count) {
  const step = (high - low) / (count - 1);
  return Array.from({ length: count }, (_, k) => (k === count - 1 ? high : k * step + low));
}

/** The two sets of dots in one panel: blue dots at equal steps of t, rings at equal lengths. */
class DotSets {
  constructor(panel) {
    this.ring = new Dots(panel, EQUAL_LENGTH, { size: RING, layer: 4 });
    this.hole = new Dots(panel, STYLE.palette.background, { size: RING - 5, layer: 5 });
    this.rim = new Dots(panel, STYLE.palette.background, { size: DOT + 4, layer: 6 });
    this.dot = new Dots(panel, EQUAL_T, { size: DOT, layer: 7 });
  }

  place(equalT, equalLength) {
    this.ring.place(equalLength);
    this.hole.place(equalLength);
    this.rim.place(equalT);
    this.dot.place(equalT);
  }
}

/** A panel of one function of t (the speed, the length) with its joints and both sets of dots. */
class OverT {
  constructor(figure, title, key, colour) {
    this.panel = figure.panel({ title, limits: [0, 1, 0, 1], x: figure.text("t"), y: "", grid: false });
    this.joints = new Joints(this.panel);
    this.line = line(this.panel, colour, { layer: 3 });
    this.dots = new DotSets(this.panel);
    this.range = null;
    this.panel.legend([{ label: figure.text(key), colour }]);
  }

  /** The function through [t, value] samples, from 0 up; dots at [t, value] pairs. */
  draw(spline, t, values, equalT, equalLength) {
    this.line.set(t, values);
    this.range = fitted(this.range, [0, ...values]);
    const [tmin, tmax] = spline.domain;
    this.panel.setLimits([tmin, tmax, ...this.range]);
    this.joints.set(spline.knots);
    this.dots.place(equalT, equalLength);
  }
}

class ArcLengthFigure extends PointsFigure {
  constructor(root, model) {
    super(root, model, "ArcLengthApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.knots = this.choice(this.text("knots"), KNOT_KINDS.map((kind) => [kind, this.text(kind)]), (knots) => this.change({ knots }));
    this.counter = this.integerSlider(this.text("count"), COUNT_RANGE, (count) => this.change({ count }));

    const limits = this.state.limits;
    this.curvePanel = this.panel({ title: this.text("curve panel"), limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.dots = new DotSets(this.curvePanel);
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    this.curvePanel.legend([
      { label: this.text("curve"), colour: palette.curve },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("equal t"), colour: EQUAL_T, marker: true },
      { label: this.text("equal length"), colour: EQUAL_LENGTH, marker: true },
    ]);
    this.speed = new OverT(this, this.text("speed panel"), "speed", palette.tangent);
    this.lengths = new OverT(this, this.text("length panel"), "length", palette.curve);
    this.total = this.readout(this.text("total"));
    this.knotsNote = this.readout(this.text("knots note"));
    this.rebuild();
    this.ready = true;
  }

  /** The curve is sampled by its length on screen: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { length: this.length, equal_t: this.equalT, equal_length: this.equalLength };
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
    const { points, point, knots, count } = this.state;
    const usable = usableKnots(points, knots);
    const spline = naturalSpline(points, { knots: usable });
    const arc = new ArcLength(spline);
    this.length = arc.total;
    const steps = linspace(...spline.domain, count);
    const parameters = linspace(0, this.length, count).map((s) => arc.parameter(s));
    this.equalT = steps.map((t) => spline.at(t));
    this.equalLength = parameters.map((t) => spline.at(t));
    this.curve.set(...splinePath(spline, this.curvePanel.pixel));
    this.dots.place(this.equalT, this.equalLength);
    this.movable.place(points);
    this.movable.select(point);

    const speed = (t) => Math.hypot(...spline.at(t, 1));
    const [t, velocity] = derivativeSamples(spline, 1, SAMPLES);
    const pair = (ts, value) => ts.map((time) => [time, value(time)]);
    this.speed.draw(spline, t, velocity.map((v) => Math.hypot(...v)), pair(steps, speed), pair(parameters, speed));
    const along = linspace(...spline.domain, SAMPLES * spline.segments + 1);
    const at = (time) => arc.at(time);
    this.lengths.draw(spline, along, along.map(at), pair(steps, at), pair(parameters, at));

    this.total.show(this.number(this.length, 2));
    this.knotsNote.show(usable === knots ? this.text(knots) : this.text("knots instead", { kind: this.text(knots) }));
    this.knots.set(knots);
    this.counter.show(count);
    this.showPoint();
    this.render();
    this.drawing = false;
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const ArcLengthApp = mountable(ArcLengthFigure);
