// The end conditions side by side, live (cubic_curves.figures.natural.EndConditionsApp): one set
// of points in five panels (natural, clamped, not-a-knot, given second derivatives, closed),
// each with its curve, tangents and a note of what its ends promise. natural.js re-exports it.

import { APPS, STYLE } from "./constants.js";
import { MovablePoints, PointsFigure, SharedPoints, arrows, clamp, line, mountable, polar, splinePath, tangentFromTip, tipsOf } from "./figure.js";
import { jointJumps, naturalTangents, splineThrough } from "./math.js";

// From the Python app (figures/natural.py): the panels in order, the arrows' scales, the ranges.
const {
  ends: ENDS,
  second_derivative_scale: SECOND_DERIVATIVE_SCALE, // Q'' at the ends at a tenth of its length
  max_angle: MAX_ANGLE, // degrees
  max_length: MAX_LENGTH, // the longest clamped tangent: a dragged tip stops there
  max_second_derivative: MAX_SECOND_DERIVATIVE, // each component of a given Q''
} = APPS.EndConditionsApp.shared;
const TANGENT_SCALE = STYLE.tangent_scale; // tangents at half their length

class EndConditions extends PointsFigure {
  constructor(root, model) {
    super(root, model, "EndConditionsApp");
    const palette = STYLE.palette;
    this.pointControls();
    const angle = { min: -MAX_ANGLE, max: MAX_ANGLE, step: 5, digits: 0 };
    const length = { min: 0, max: MAX_LENGTH, step: 0.5, digits: 1 };
    this.angles = [];
    this.lengths = [];
    for (const end of [0, 1]) {
      this.angles.push(this.slider("", angle, (value) => this.setTangent(end, { angle: value })));
      this.lengths.push(this.slider("", length, (value) => this.setTangent(end, { length: value })));
    }

    const limits = this.state.limits;
    this.views = {};
    for (const ends of ENDS) {
      const panel = this.panel({ title: this.text(ends), limits, equal: true, x: this.text("x"), y: this.text("y") });
      this.views[ends] = {
        panel,
        curve: line(panel, palette.curve, { layer: 3 }),
        // A clamped end's tangent tip is a handle that carries its own name.
        arrows: arrows(panel, palette.tangent, { names: (i, count) => (ends === "clamped" && (i === 0 || i === count - 1) ? null : `${this.name(i)}'`) }),
        note: this.readout("", { panel }),
      };
    }
    const second = this.views["second-derivative"];
    second.accelerations = arrows(second.panel, palette["second derivative"]);
    this.movable = new SharedPoints(
      ENDS.map((ends) => this.views[ends].panel),
      {
        names: (i) => this.name(i),
        onMove: (index, position, final) => this.move(index, position, final),
        onFocus: (index) => this.choose(index),
      },
    );
    const handle = { handle: true, size: STYLE.marker_size / 2.5 };
    this.tangentTips = new MovablePoints(this.views.clamped.panel, {
      ...handle,
      names: (end) => `${this.endName(end)}'`,
      colour: palette.tangent,
      onMove: (end, position, final) => this.moveTangentTip(end, position, final),
    });
    this.secondTips = new MovablePoints(second.panel, {
      ...handle,
      names: (end) => `${this.endName(end)}''`,
      colour: palette["second derivative"],
      onMove: (end, position, final) => this.moveSecondTip(end, position, final),
    });
    this.rebuild();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curves sampled by them: a new width redraws. */
  resized() {
    if (this.ready && !this.drawing) this.redraw();
  }

  /** P0 or Pn: the points at the ends (end 0 or 1). */
  endName(end) {
    return this.name(end === 0 ? 0 : this.state.points.length - 1);
  }

  computed() {
    return { tangents: this.tangents, notes: this.noteValues };
  }

  /** Everything that depends on the number of points or the limits, then a redraw. */
  rebuild() {
    const { points, limits } = this.state;
    const palette = STYLE.palette;
    const last = points.length - 1;
    this.limitPoints();
    for (const end of [0, 1]) {
      const name = `${this.endName(end)}'`;
      this.angles[end].input.labels[0].textContent = this.text("angle", { name });
      this.lengths[end].input.labels[0].textContent = this.text("length", { name });
    }
    const labels = {
      natural: this.text("natural note"),
      clamped: this.text("clamped note"),
      "not-a-knot": this.text("not-a-knot note", { first: this.name(Math.min(1, last)), last: this.name(Math.max(last - 1, 0)) }),
      "second-derivative": this.text("second-derivative note"),
      closed: this.text("closed note", { name: this.name(0) }),
    };
    const scale = this.number(TANGENT_SCALE);
    for (const ends of ENDS) {
      const { panel, note } = this.views[ends];
      note.output.parentElement.firstElementChild.textContent = labels[ends];
      panel.setLimits(limits);
      panel.legend([
        { label: this.text("curve"), colour: palette.curve },
        { label: this.text("points"), colour: palette.points, marker: true },
        { label: this.text("tangents", { scale }), colour: palette.tangent },
        ...(ends === "second-derivative"
          ? [{ label: this.text("second derivatives", { scale: this.number(SECOND_DERIVATIVE_SCALE) }), colour: palette["second derivative"] }]
          : []),
      ]);
    }
    this.redraw();
  }

  changed(name) {
    if (name === "points" || name === "limits") this.rebuild();
    else this.redraw();
  }

  /** New angle and/or length of the clamped P0' (end 0) or Pn' (end 1): a slider, or a tip. */
  setTangent(end, { angle, length }, final = false) {
    const name = end === 0 ? "start" : "end";
    const [oldAngle, oldLength] = this.state[name];
    this.update({ [name]: [angle ?? oldAngle, length ?? oldLength] });
    this.redraw();
    if (final) this.flush();
  }

  /** A clamped tangent's tip moved: the tangent is twice the arrow (at most MAX_LENGTH long). */
  moveTangentTip(end, position, final) {
    const point = this.state.points[end === 0 ? 0 : this.state.points.length - 1];
    const tip = clamp(position, this.state.limits);
    this.setTangent(end, tangentFromTip(point, tip, TANGENT_SCALE, MAX_LENGTH, MAX_ANGLE), final);
  }

  /** A given Q'''s tip moved: Q'' is ten times the arrow, each component within its range. */
  moveSecondTip(end, position, final) {
    const point = this.state.points[end === 0 ? 0 : this.state.points.length - 1];
    const tip = clamp(position, this.state.limits);
    const value = tip.map((v, axis) => {
      const component = (v - point[axis]) / SECOND_DERIVATIVE_SCALE;
      return Math.min(Math.max(component, -MAX_SECOND_DERIVATIVE), MAX_SECOND_DERIVATIVE);
    });
    const values = this.state.end_second_derivatives.slice();
    values[end] = value;
    this.update({ end_second_derivatives: values });
    this.redraw();
    if (final) this.flush();
  }

  redraw() {
    this.drawing = true;
    const { points, point, start, end, end_second_derivatives: second } = this.state;
    this.endTangents = polar([start, end]); // P0', Pn'
    const given = { clamped: { endTangents: this.endTangents }, "second-derivative": { endSecondDerivatives: second } };
    this.tangents = {};
    const splines = {};
    for (const ends of ENDS) {
      const options = { ends, ...given[ends] };
      const tangents = naturalTangents(points, options);
      const spline = splineThrough(points, tangents, options);
      const view = this.views[ends];
      view.curve.set(...splinePath(spline, view.panel.pixel));
      view.arrows.set(points, tipsOf(points, tangents, TANGENT_SCALE));
      this.tangents[ends] = tangents;
      splines[ends] = spline;
    }
    const ends = [points[0], points[points.length - 1]];
    const tangentTips = tipsOf(ends, this.endTangents, TANGENT_SCALE);
    this.tangentTips.place(tangentTips);
    const secondTips = tipsOf(ends, second, SECOND_DERIVATIVE_SCALE);
    this.views["second-derivative"].accelerations.set(ends, secondTips);
    this.secondTips.place(secondTips);
    this.movable.place(points);
    this.movable.select(point);
    this.noteValues = this.notesOf(splines);
    this.showNotes();
    this.showPoint();
    for (const [k, [angle, length]] of [start, end].entries()) {
      this.angles[k].show(angle);
      this.lengths[k].show(length);
    }
    this.render();
    this.drawing = false;
  }

  /** What each note shows, as the Python app's end_notes computes it. */
  notesOf(splines) {
    const { natural, "not-a-knot": notAKnot, "second-derivative": second, closed } = splines;
    const [t0, tn] = natural.domain;
    const acceleration = Math.max(...[t0, tn].map((t) => Math.hypot(...natural.at(t, 2))));
    const jumps = natural.segments > 1 ? jointJumps(notAKnot, 3) : [];
    return {
      natural: acceleration,
      clamped: this.endTangents,
      "not-a-knot": Math.max(0, ...(jumps.length ? [jumps[0], jumps[jumps.length - 1]] : [])),
      "second-derivative": second.domain.map((t) => second.at(t, 2)),
      closed: jointJumps(closed, 2, true)[0],
    };
  }

  showNotes() {
    const values = this.noteValues;
    const small = (value) => this.number(value, 1, { exponential: true });
    const vector = ([x, y]) => `(${this.number(x)}${this.words.decimal === "," ? "; " : ", "}${this.number(y)})`;
    const [start, end] = values.clamped;
    const [first, last] = values["second-derivative"];
    const texts = {
      natural: small(values.natural),
      clamped: `${this.endName(0)}' = ${vector(start)}, ${this.endName(1)}' = ${vector(end)}`,
      "not-a-knot": small(values["not-a-knot"]),
      "second-derivative": this.text("and", { first: vector(first), last: vector(last) }),
      closed: small(values.closed),
    };
    for (const ends of ENDS) this.views[ends].note.show(texts[ends]);
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const EndConditionsApp = mountable(EndConditions);
