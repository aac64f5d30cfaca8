// Knots, live (cubic_curves.figures.knots): the natural spline through the same points with
// uniform, chord and centripetal knots side by side, each panel noting its knots, and dots at
// equal steps of t; no curve where two consecutive points coincide (those knots do not exist).

import { APPS, KNOT_KINDS, STYLE } from "./constants.js";
import { Dots, PointsFigure, SharedPoints, line, mountable, splinePath } from "./figure.js";
import { naturalSpline, resolveKnots } from "./math.js";

const { steps_per_segment: STEPS_PER_SEGMENT } = APPS.KnotsApp.shared; // dots at equal steps of t
const DOT = STYLE.marker_size * 0.6; // a dot's diameter in pixels, and its white rim around it

/**
 * The knots of a kind, or null where they do not exist (numeric raises, math.js throws), or
 * do not increase strictly (points closer than the float's precision), as the Python app's knots_of.
 */
export function knotsOf(points, kind) {
  try {
    const knots = resolveKnots(points, kind);
    return knots.every((t, i) => i === 0 || t > knots[i - 1]) ? knots : null;
  } catch {
    return null;
  }
}

class Knots extends PointsFigure {
  constructor(root, model) {
    super(root, model, "KnotsApp");
    const palette = STYLE.palette;
    this.pointControls();
    this.stepsBox = this.checkbox(this.text("steps"), (shown) => {
      this.update({ steps: shown });
      this.rebuild();
    });
    const limits = this.state.limits;
    this.views = {};
    for (const kind of KNOT_KINDS) {
      const panel = this.panel({ title: this.text(kind), limits, equal: true, x: this.text("x"), y: this.text("y") });
      this.views[kind] = {
        panel,
        curve: line(panel, palette.curve, { layer: 3 }),
        rims: new Dots(panel, palette.background, { size: DOT + 4, layer: 6 }),
        dots: new Dots(panel, palette.curve, { size: DOT, layer: 7 }),
        note: this.readout(this.text("knots"), { panel }),
      };
    }
    this.movable = new SharedPoints(
      KNOT_KINDS.map((kind) => this.views[kind].panel),
      {
        names: (i) => this.name(i),
        onMove: (index, position, final) => this.move(index, position, final),
        onFocus: (index) => this.choose(index),
      },
    );
    this.rebuild();
    this.ready = true;
  }

  /** The curves are sampled by their length on screen: a new width redraws. */
  resized() {
    if (this.ready && !this.drawing) this.redraw();
  }

  computed() {
    return { knots: this.knots };
  }

  /** Everything that depends on the number of points, the limits or the checkbox, then a redraw. */
  rebuild() {
    const { points, limits, steps } = this.state;
    const palette = STYLE.palette;
    this.limitPoints();
    for (const kind of KNOT_KINDS) {
      const panel = this.views[kind].panel;
      panel.setLimits(limits);
      panel.legend([
        { label: this.text("curve"), colour: palette.curve },
        { label: this.text("points"), colour: palette.points, marker: true },
        ...(steps ? [{ label: this.text("dots"), colour: palette.curve, marker: true }] : []),
      ]);
    }
    this.redraw();
  }

  changed(name) {
    if (name === "points" || name === "limits" || name === "steps") this.rebuild();
    else this.redraw();
  }

  redraw() {
    this.drawing = true;
    const { points, point, steps } = this.state;
    this.knots = {};
    for (const kind of KNOT_KINDS) {
      const view = this.views[kind];
      const knots = knotsOf(points, kind);
      this.knots[kind] = knots;
      const drawn = knots !== null;
      view.curve.show(drawn);
      view.dots.show(drawn && steps);
      view.rims.show(drawn && steps);
      if (drawn) {
        const spline = naturalSpline(points, { knots });
        view.curve.set(...splinePath(spline, view.panel.pixel));
        if (steps) {
          const [low, high] = spline.domain;
          const count = STEPS_PER_SEGMENT * spline.segments + 1;
          const at = Array.from({ length: count }, (_, k) => spline.at(low + ((high - low) * k) / (count - 1)));
          view.dots.place(at);
          view.rims.place(at);
        }
        view.note.show(this.text("values", { values: knots.map((t) => this.tick(Number(t.toPrecision(3)))).join(", ") }));
      } else {
        view.note.show(this.text("no knots"));
      }
    }
    this.movable.place(points);
    this.movable.select(point);
    this.stepsBox.set(steps);
    this.showPoint();
    this.render();
    this.drawing = false;
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const KnotsApp = mountable(Knots);
