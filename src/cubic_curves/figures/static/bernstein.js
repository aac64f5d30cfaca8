// The Bernstein polynomials, live (cubic_curves.figures.bernstein): J_{n,0} … J_{n,n} on [0, 1],
// their values at u as dots, their sum dotted (1 for every u), the degree and u on sliders.

import { APPS, STYLE } from "./constants.js";
import { Figure, Functions, MovablePoints, line, mountable } from "./figure.js";
import { bernstein } from "./math.js";

const { max_degree: MAX_DEGREE } = APPS.BernsteinApp.shared;
const SAMPLES = STYLE.basis_samples; // as plotting's basis figures
const FRAME = [-0.02, 1.02, -0.05, 1.15]; // as plotting's basis figure of [0, 1] values summing to 1
const SUBSCRIPT = "₀₁₂₃₄₅₆₇₈₉";

/** J₃,₁: the indices as subscript digits (the Python app's function_name). */
const subscript = (k) => String(k).replace(/\d/g, (digit) => SUBSCRIPT[digit]);

class Bernstein extends Figure {
  constructor(root, model) {
    super(root, model, "BernsteinApp");
    this.degree = this.integerSlider(this.text("degree"), { min: 1, max: MAX_DEGREE }, (n) => {
      this.update({ n });
      this.redraw();
    });
    this.u = this.slider(this.text("u"), { min: 0, max: 1, step: 0.01, digits: 2 }, (u) => this.setU(u));
    this.total = this.readout(this.text("total"));
    this.largest = this.readout(this.text("largest"));
    this.basis = this.panel({ title: this.text("panel", { n: this.state.n }), limits: FRAME, aspect: 0.7, x: this.text("u"), y: "" });
    line(this.basis, STYLE.palette.frame, { width: 1, layer: 2 }).set([FRAME[0], FRAME[1]], [0, 0]);
    this.functions = new Functions(this.basis, { sum: true });
    // u as a handle on the axis too: dragged along it, or moved by keys.
    this.uHandle = new MovablePoints(this.basis, {
      names: () => this.text("u"),
      handle: true,
      colour: STYLE.palette["moving point"],
      step: 0.01,
      bigStep: 0.1,
      onMove: (_, [u], final) => this.setU(Math.min(Math.max(u, 0), 1), final),
    });
    this.us = Array.from({ length: SAMPLES }, (_, k) => k / (SAMPLES - 1));
    this.redraw();
  }

  computed() {
    return { values: this.values, total: this.values.reduce((sum, value) => sum + value, 0) };
  }

  name(i) {
    return this.text("function", { n: subscript(this.state.n), i: subscript(i) });
  }

  /** The functions of a new degree: their samples, the title and the legend. */
  relabel(n) {
    this.shown = n;
    const indices = Array.from({ length: n + 1 }, (_, i) => i);
    this.samples = this.us.map((u) => indices.map((i) => bernstein(n, i, u)));
    this.basis.caption.textContent = this.text("panel", { n });
    this.basis.legend([
      ...indices.map((i) => ({ label: this.name(i), colour: this.functions.colour(i) })),
      { label: this.text("sum"), colour: STYLE.palette.frame, dots: true },
    ]);
  }

  setU(u, final = false) {
    this.update({ u });
    this.redraw();
    if (final) this.flush();
  }

  redraw() {
    const { n, u } = this.state;
    if (n !== this.shown) this.relabel(n);
    this.values = Array.from({ length: n + 1 }, (_, i) => bernstein(n, i, u));
    this.functions.draw(this.us, this.samples, u, this.values);
    this.uHandle.place([[u, FRAME[2]]]);
    this.degree.show(n);
    this.u.show(u);
    const { total } = this.computed();
    this.total.show(this.number(total, 3));
    const top = this.values.indexOf(Math.max(...this.values));
    this.largest.show(`${this.name(top)} = ${this.number(this.values[top], 3)}`);
    this.render();
  }
}

/** The app as the loaders call it: mount in `root`, driven by `model`. */
export const BernsteinApp = mountable(Bernstein);
