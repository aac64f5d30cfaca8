// Catmull-Rom and Kochanek–Bartels, live (cubic_curves.figures.catmull_rom): the curve with its
// tangents (two at a corner) and the natural spline dashed through the same points, the knots,
// tension, continuity and bias, and Q''(t) of each across the joints with its largest jump.

import { APPS, KNOT_KINDS, STYLE } from "./constants.js";
import { Derivative, MovablePoints, PointsFigure, arrows, line, mountable, splinePath, tipsOf } from "./figure.js";
import { knotsOf } from "./knots.js";
import { HermiteSpline, jointJumps, kochanekBartelsTangents, naturalSpline, resolveKnots } from "./math.js";

const TANGENT_SCALE = STYLE.tangent_scale; // arrows at half their length
const { parameters: PARAMETERS } = APPS.CatmullRomApp.shared; // the Python traits, in order
const WEIGHT = { min: -1, max: 1, step: 0.05, digits: 2 }; // each of T, C, B in [−1, 1]

/** The knots asked for, or uniform ones where they do not exist (as the Python app's usable_knots). */
function usableKnots(points, knots) {
  return knotsOf(points, knots) === null ? "uniform" : knots;
}

function largestJump(spline, nu) {
  return Math.max(0, ...jointJumps(spline, nu));
}

class CatmullRom extends PointsFigure {
  constructor(root, model) {
    super(root, model, "CatmullRomApp");
    const palette = STYLE.palette;
    this.pointControls();
    const kinds = KNOT_KINDS.map((kind) => [kind, this.text(kind)]);
    this.knotChoice = this.choice(this.text("knots"), kinds, (knots) => {
      this.update({ knots });
      this.redraw();
      this.flush();
    });
    this.weights = PARAMETERS.map((name) =>
      this.slider(this.text(name), WEIGHT, (value) => {
        this.update({ [name]: value });
        this.redraw();
      }),
    );

    this.curvePanel = this.panel({ title: "", limits: this.state.limits, equal: true, x: this.text("x"), y: this.text("y") });
    this.naturalCurve = line(this.curvePanel, palette.comparison, { dash: true, layer: 4 });
    this.curve = line(this.curvePanel, palette.curve, { layer: 3 });
    this.leavingArrows = arrows(this.curvePanel, palette.tangent, { names: (i) => `${this.name(i)}'` });
    this.arrivingArrows = arrows(this.curvePanel, palette.tangent);
    this.movable = new MovablePoints(this.curvePanel, {
      names: (i) => this.name(i),
      onMove: (index, position, final) => this.move(index, position, final),
      onFocus: (index) => this.choose(index),
    });
    const panel = this.curvePanel;
    this.curveNote = this.readout(this.text("curve note"), { panel });
    this.knotsNote = this.readout(this.text("knots note"), { panel });
    this.cornerNote = this.readout(this.text("corner note"), { panel });
    this.accelerations = {};
    this.jumpNotes = {};
    const colour = palette["second derivative"];
    for (const key of ["curve", "natural"]) {
      const view = new Derivative(this, { title: "", nu: 2, colour });
      view.panel.legend([
        { label: this.text("x''"), colour },
        { label: this.text("y''"), colour, dash: true },
      ]);
      this.accelerations[key] = view;
      this.jumpNotes[key] = this.readout(this.text("jump note"), { panel: view.panel });
    }
    this.accelerations.natural.panel.setTitle(this.text("acceleration panel", { name: this.text("natural") }));
    this.rebuild();
    this.ready = true;
  }

  /** The arrow heads are sized in pixels, the curve sampled by them: a new width redraws. */
  resized(panel) {
    if (panel === this.curvePanel && this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { tangents: this.tangents, jumps: this.jumps, corner: this.corner };
  }

  /** Everything that depends on the number of points or the limits, then a redraw. */
  rebuild() {
    const { limits } = this.state;
    this.limitPoints();
    this.curvePanel.setLimits(limits);
    this.named = null; // the legend and titles follow at the redraw
    this.redraw();
  }

  changed(name) {
    if (name === "points" || name === "limits") this.rebuild();
    else this.redraw();
  }

  /** The curve's name: Catmull-Rom while T = C = B = 0, Kochanek–Bartels otherwise. */
  curveName(plain) {
    return this.text(plain ? "Catmull-Rom" : "Kochanek-Bartels");
  }

  /** Titles and the legend when the curve's name changes. */
  rename(plain) {
    if (this.named === plain) return;
    this.named = plain;
    const palette = STYLE.palette;
    const name = this.curveName(plain);
    this.curvePanel.setTitle(this.text("curve panel", { name }));
    this.accelerations.curve.panel.setTitle(this.text("acceleration panel", { name }));
    this.curvePanel.legend([
      { label: name, colour: palette.curve },
      { label: this.text("natural curve"), colour: palette.comparison, dash: true },
      { label: this.text("points"), colour: palette.points, marker: true },
      { label: this.text("tangents", { scale: this.number(TANGENT_SCALE) }), colour: palette.tangent },
    ]);
  }

  redraw() {
    this.drawing = true;
    const { points, point, knots: asked } = this.state;
    const weights = Object.fromEntries(PARAMETERS.map((name) => [name, this.state[name]]));
    const knots = usableKnots(points, asked);
    const [arriving, leaving] = kochanekBartelsTangents(points, { ...weights, knots });
    this.tangents = { arriving, leaving };
    // as numeric.kochanek_bartels_spline: each segment leaves its point with the leaving tangent
    const spline = new HermiteSpline(points, arriving, resolveKnots(points, knots), leaving);
    const natural = naturalSpline(points, { knots });
    const pixel = this.curvePanel.pixel;
    this.curve.set(...splinePath(spline, pixel));
    this.naturalCurve.set(...splinePath(natural, pixel));
    this.leavingArrows.set(points, tipsOf(points, leaving, TANGENT_SCALE));
    // Where the arriving tangent differs (a corner), its arrow ends at the point.
    const corners = points.map((_, i) => i).filter((i) => arriving[i].some((v, axis) => v !== leaving[i][axis]));
    this.arrivingArrows.set(
      tipsOf(corners.map((i) => points[i]), corners.map((i) => arriving[i]), -TANGENT_SCALE),
      corners.map((i) => points[i]),
    );
    this.movable.place(points);
    this.movable.select(point);
    this.jumps = { curve: largestJump(spline, 2), natural: largestJump(natural, 2) };
    this.corner = largestJump(spline, 1);
    this.accelerations.curve.draw(spline);
    this.accelerations.natural.draw(natural);

    const plain = PARAMETERS.every((name) => weights[name] === 0);
    this.rename(plain);
    const shown = Object.fromEntries(PARAMETERS.map((name) => [name[0].toUpperCase(), this.number(weights[name], 2)]));
    this.curveNote.show(plain ? this.text("is Catmull-Rom") : this.text("is Kochanek-Bartels", shown));
    this.knotsNote.show(knots === asked ? this.text(asked) : this.text("knots instead", { kind: this.text(asked) }));
    this.cornerNote.show(this.significant(this.corner));
    for (const key of ["curve", "natural"]) this.jumpNotes[key].show(this.significant(this.jumps[key]));

    this.showPoint();
    this.knotChoice.set(asked);
    PARAMETERS.forEach((name, k) => this.weights[k].show(weights[name]));
    this.render();
    this.drawing = false;
  }

  /** A jump for a reader: two significant digits, or the exponent form when it is tiny. */
  significant(value) {
    if (value !== 0 && Math.abs(value) < 1e-3) return this.number(value, 1, { exponential: true });
    return this.tick(Number(value.toPrecision(2)));
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const CatmullRomApp = mountable(CatmullRom);
