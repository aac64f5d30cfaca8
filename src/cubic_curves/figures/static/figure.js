// What every live figure shares, and the one module a topic module imports from: the root and
// its DOM contract, the state and its sync, the words (from Python, in the figure's language),
// labelled native controls; panels and what they draw (panel.js) and what a student moves
// (points.js) are re-exported from here.
//
// A figure talks to a model with get/set/save_changes/on/off: anywidget's model in JupyterLab,
// site.js's local model on the static site. The figure draws at once on every change; the
// kernel hears of it after the frame is painted, at most ten times a second during a drag and
// at once when a move ends, never awaited.
//
// The shared helpers, one line each (the signatures are in their doc comments):
//   figure.panel(options)                      a titled board with a legend (Panel)
//   figure.select(label, options, onChange)    a <select> of named options, by index
//   figure.slider(label, range, onInput)       a slider for u, t, x … with its value shown
//   figure.integerSlider(label, range, onInput) the same for an integer (a degree n)
//   figure.choice(label, options, onChange)    one of several named options (radio buttons)
//   figure.checkbox(label, onChange)           a checkbox with its label
//   figure.readout(label, {panel})             a live line of text (<output>), selectable
//   line(panel, colour, options)               a curve through data arrays, solid/dashed/dotted
//   splinePath(spline, panel.pixel)            a spline's samples for line.set, as fine as the screen
//   arrows(panel, colour)                      many arrows as one element (tangents)
//   new Marker(panel, colour)                  a dot that moves along a curve, Q(u)
//   new Label(panel, text)                     a word beside a data position (P0' by its arrow)
//   panel.setTitle(text)                       a panel's new caption (the degree changed)
//   new Joints(panel)                          a spline's joints over t: dotted uprights, ticks
//   new Derivative(figure, {title, nu, colour}) a panel of Q^(nu)(t) across the joints
//   new Functions(panel, {sum})                functions of u or t, dots at u, a dotted sum
//   fitted(range, values)                      y limits that stay while the values fit them
//   new Dots(panel, colour, {size})            dots at data positions, one path (equal steps)
//   new MovablePoints(panel, options)          points or handles moved by mouse, touch, keys
//   new SharedPoints(panels, options)          one set of points in several panels
//   class X extends PointsFigure               a figure of movable points: chooser, x/y sliders
//   mountable(App)                             the function a topic module exports per app

import { APPS, FIGURE_STRINGS, STYLE } from "./constants.js";
import { NS, element, formatted, plain, same, suppressed, uid } from "./dom.js";
import { Panel } from "./panel.js";
import { clamp } from "./points.js";

const SYNC_INTERVAL = 100; // ms between two messages to the kernel while a drag goes on

export { suppressed } from "./dom.js";
export { Arrows, COMPONENT_DASH, DERIVATIVE_SAMPLES, Derivative, Dots, Functions, Joints, Label, Line, Marker, Panel, arrows, fitted, line, splinePath } from "./panel.js";
export { MovablePoints, SharedPoints, clamp, polar, tangentFromTip, tipsOf } from "./points.js";

export class Figure {
  /**
   * @param root  the element the figure is built in (its old content goes)
   * @param model get/set/save_changes/on/off, holding the traits under their Python names
   * @param app   the Python class's name: its topic, traits and words come from Python (APPS)
   */
  constructor(root, model, app) {
    const { topic, traits, strings } = APPS[app];
    this.app = app;
    this.root = root;
    this.model = model;
    this.traits = traits;
    this.pending = new Set();
    this.frame = null; // the next frame's callback, then the task that sends after it
    this.timer = null;
    this.sent = -Infinity; // when the model last heard of a change
    this.cleanups = [];
    this.panels = [];
    this.state = Object.fromEntries(traits.map((name) => [name, plain(model.get(name))]));
    this.language = this.state.language;
    this.words = { ...FIGURE_STRINGS[this.language], ...strings[this.language] };
    root.replaceChildren();
    root.classList.add(NS);
    root.dataset.cubicFigure = topic;
    root.dataset.app = app;
    root.lang = this.language;
    root.style.setProperty("--cubic-focus", STYLE.palette.curve);
    root.style.setProperty("--cubic-background", STYLE.palette.background);
    root.style.setProperty("--cubic-text", STYLE.palette.text);
    // Lumino (JupyterLab) matches no keyboard shortcut for a key pressed inside an element
    // with this attribute. Its walk up from the key's target tests a binding's selector before
    // the attribute, and ":focus" selectors match the target itself, so every focusable part
    // of the figure carries it too (suppressed()).
    suppressed(root);
    root.setAttribute("role", "group");
    root.setAttribute("aria-label", this.text("title"));
    this.controls = element("div", { class: `${NS}__controls` });
    this.body = element("div", { class: `${NS}__panels` });
    this.notes = element("div", { class: `${NS}__notes` }); // readouts, below the panels
    root.append(this.controls, this.body, this.notes);
    for (const name of traits) {
      if (name === "language") continue; // a new language builds the figure anew (mountable)
      const handler = () => this.received(name);
      model.on(`change:${name}`, handler);
      this.cleanups.push(() => model.off(`change:${name}`, handler));
    }
  }

  // ------------------------------------------------------------------------- words

  /** The figure's word `key` in its language (from Python), its {fields} filled in. */
  text(key, fields = {}) {
    const template = this.words[key];
    if (template === undefined) throw new Error(`${this.app}.strings has no ${JSON.stringify(key)}: add it in Python`);
    return template.replace(/\{(\w+)\}/g, (_, name) => String(fields[name]));
  }

  /** A number for a reader: `digits` decimals (or exponent form), the language's decimal mark. */
  number(value, digits = 1, { exponential = false } = {}) {
    return formatted(value, digits, this.words.decimal, exponential);
  }

  /** A tick label: the shortest form of the value, the language's decimal mark. */
  tick(value) {
    return Number(value.toPrecision(12)).toString().replace(".", this.words.decimal).replace("-", "\u2212");
  }

  // ------------------------------------------------------------------ state and sync

  /** A trait changed in the model (set from Python, or echoed): follow it if it is news. */
  received(name) {
    const value = plain(this.model.get(name));
    if (same(value, this.state[name])) return; // our own change coming back
    this.state[name] = value;
    this.changed(name);
  }

  /** Hook: the app redraws after a trait changed from outside. */
  changed(_name) {
    this.redraw();
  }

  /** Hook: a panel changed its size or limits (arrows and the like are sized in pixels). */
  resized(_panel) {}

  /** Hook: what the app computes from its state, published beside it (e.g. tangents). */
  computed() {
    return {};
  }

  /** Draw what changed in every panel, then publish the state: the end of every redraw. */
  render() {
    for (const panel of this.panels) panel.render();
    this.root.dataset.state = JSON.stringify({ ...this.state, ...this.computed() });
  }

  /**
   * Change traits here at once; tell the model after the frame that shows the change is
   * painted (a task queued from the frame's callback: the message never delays the pixels),
   * and during a drag at most every SYNC_INTERVAL ms (each message costs JupyterLab a kernel
   * round of busy and idle); `flush()` at the end of a move sends at once.
   */
  update(values) {
    Object.assign(this.state, values);
    for (const name of Object.keys(values)) this.pending.add(name);
    if (this.frame === null && this.timer === null) {
      this.frame = requestAnimationFrame(() => {
        this.frame = null;
        const wait = Math.max(0, this.sent + SYNC_INTERVAL - performance.now());
        this.timer = setTimeout(() => this.flush(), wait);
      });
    }
  }

  /** Send what changed now (a move ended, or the time came): one message, never awaited. */
  flush() {
    cancelAnimationFrame(this.frame);
    clearTimeout(this.timer);
    [this.frame, this.timer] = [null, null];
    if (!this.pending.size) return;
    for (const name of this.pending) this.model.set(name, plain(this.state[name]));
    this.pending.clear();
    this.model.save_changes();
    this.sent = performance.now();
  }

  /** A panel: a titled JSXGraph board that fills the column, with a legend below (Panel). */
  panel(options) {
    const panel = new Panel(this, options);
    this.panels.push(panel);
    return panel;
  }

  destroy() {
    this.flush();
    for (const cleanup of this.cleanups) cleanup();
    for (const panel of this.panels) panel.destroy();
  }

  // ------------------------------------------------------------------ labelled controls

  control(...children) {
    const control = element("div", { class: `${NS}__control` }, ...children);
    this.controls.append(control);
    return control;
  }

  /** A <select> with a linked <label>; `onChange(index)`; `setOptions(labels)`, `set(index)`. */
  select(label, options, onChange) {
    const id = uid("select");
    const input = suppressed(element("select", { id, class: `${NS}__select` }));
    this.control(element("label", { for: id }, label), input);
    input.addEventListener("change", () => onChange(Number(input.value)));
    const setOptions = (labels) =>
      input.replaceChildren(...labels.map((text, index) => element("option", { value: index }, text)));
    setOptions(options);
    return {
      input,
      setOptions,
      set(index) {
        if (input.value !== String(index)) input.value = index;
      },
    };
  }

  /**
   * A slider with a linked <label> and its value shown beside it (u, t, a coordinate):
   * range {min, max, step, digits (shown)}; `onInput(value)`; `show(value)`, `limit(min, max)`.
   */
  slider(label, { min, max, step, digits = 2 }, onInput) {
    const id = uid("slider");
    const input = suppressed(element("input", { id, type: "range", min, max, step, class: `${NS}__range` }));
    const shown = element("output", { for: id, class: `${NS}__value` });
    this.control(element("label", { for: id }, label), input, shown);
    input.addEventListener("input", () => onInput(Number(input.value)));
    return {
      input,
      show: (value) => {
        if (Number(input.value) !== value) input.value = value;
        const text = this.number(value, digits);
        if (shown.textContent !== text) shown.textContent = text;
        input.setAttribute("aria-valuetext", text);
      },
      limit(low, high) {
        input.min = low;
        input.max = high;
      },
    };
  }

  /** A slider of whole numbers (a degree n): range {min, max}; `onInput(integer)`; as slider. */
  integerSlider(label, { min, max }, onInput) {
    return this.slider(label, { min, max, step: 1, digits: 0 }, (value) => onInput(Math.round(value)));
  }

  /**
   * One of several named options as radio buttons in a labelled group (knots: uniform, chord,
   * centripetal; ends; tangents): options [[value, label], …]; `onChange(value)`; `set(value)`.
   */
  choice(label, options, onChange) {
    const name = uid("choice");
    const inputs = new Map();
    const group = element("fieldset", { class: `${NS}__control ${NS}__choice` }, element("legend", {}, label));
    for (const [value, text] of options) {
      const input = suppressed(element("input", { type: "radio", name, value }));
      input.addEventListener("change", () => input.checked && onChange(value));
      inputs.set(value, input);
      group.append(element("label", {}, input, ` ${text}`));
    }
    this.controls.append(group);
    return {
      inputs,
      set(value) {
        const input = inputs.get(value);
        if (input && !input.checked) input.checked = true;
      },
    };
  }

  /** A checkbox inside its <label>; `onChange(checked)`; `set(checked)`, `show(visible)`. */
  checkbox(label, onChange) {
    const input = suppressed(element("input", { type: "checkbox" }));
    const control = element("label", { class: `${NS}__control ${NS}__check` }, input, ` ${label}`);
    input.addEventListener("change", () => onChange(input.checked));
    this.controls.append(control);
    return {
      input,
      set(checked) {
        if (input.checked !== checked) input.checked = checked;
      },
      show(visible) {
        control.hidden = !visible;
      },
    };
  }

  /**
   * A line of text that follows the state ("largest jump at a joint: 3.2e−16", an SVG path):
   * its label, then an <output> a reader can select and copy; it wraps. `show(text)`. Below
   * the panels, or with {panel} below that panel's legend (a note of one panel among several).
   */
  readout(label, { panel = null } = {}) {
    const id = uid("readout");
    const output = suppressed(element("output", { id, class: `${NS}__readout-value` }));
    const line = element("p", { class: `${NS}__readout` }, element("span", { id: `${id}-label` }, label), " ", output);
    output.setAttribute("aria-labelledby", `${id}-label`);
    (panel === null ? this.notes : panel.element).append(line);
    return {
      output,
      show(text) {
        if (output.textContent !== text) output.textContent = text;
      },
    };
  }
}

/**
 * A figure whose state holds points that move (`points`, or Bézier's `control`: `key`) inside
 * `limits`, one of them chosen (`point`), as figures.base.PointsFigure. A subclass calls
 * pointControls() where the chooser and the chosen point's x and y sliders go, limitPoints()
 * when the points or limits change, showPoint() in its redraw, and draws in redraw().
 */
export class PointsFigure extends Figure {
  constructor(root, model, app, { key = "points" } = {}) {
    super(root, model, app);
    this.key = key;
  }

  pointControls() {
    this.chooser = this.select(this.text("point"), [], (index) => this.choose(index));
    const range = { min: 0, max: 1, step: 0.1, digits: 1 };
    this.x = this.slider(this.text("x"), range, (x) => this.move(this.state.point, [x, this.chosen[1]], true));
    this.y = this.slider(this.text("y"), range, (y) => this.move(this.state.point, [this.chosen[0], y], true));
  }

  get chosen() {
    return this.state[this.key][this.state.point];
  }

  /** How many of the points the chooser offers: all of them (BezierApp: its n + 1). */
  get movableCount() {
    return this.state[this.key].length;
  }

  /** A point's name in the chooser and on the board: P0, P1, … */
  name(index) {
    return `${this.text("point prefix")}${index}`;
  }

  /** The chooser's names and the sliders' ranges, for the movable points and the limits. */
  limitPoints() {
    const { limits } = this.state;
    this.chooser.setOptions(Array.from({ length: this.movableCount }, (_, i) => this.name(i)));
    this.x.limit(limits[0], limits[1]);
    this.y.limit(limits[2], limits[3]);
  }

  /** The chosen point in the chooser and its coordinates on the sliders. */
  showPoint() {
    const [x, y] = this.chosen;
    this.chooser.set(this.state.point);
    this.x.show(x);
    this.y.show(y);
  }

  choose(index) {
    if (index === this.state.point) return;
    this.update({ point: index });
    this.redraw();
  }

  /** A point moved (dragged in any panel, by a key or a slider): clamped into the limits. */
  move(index, position, final) {
    const points = this.state[this.key].slice(); // rows are never changed in place, only replaced
    points[index] = clamp(position, this.state.limits);
    this.update({ [this.key]: points, point: index });
    this.redraw();
    if (final) this.flush();
  }
}

/**
 * The function a topic module exports for an app class (named as the Python class): the
 * loaders call it with a root and a model. A new `language` builds the figure anew.
 */
export function mountable(App) {
  return (root, model) => {
    let figure = new App(root, model);
    const relabel = () => {
      figure.destroy();
      figure = new App(root, model);
    };
    model.on("change:language", relabel);
    return {
      get figure() {
        return figure;
      },
      destroy() {
        model.off("change:language", relabel);
        figure.destroy();
      },
    };
  };
}
