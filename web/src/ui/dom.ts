// A few DOM helpers, so the views read as layout rather than DOM calls.

type Child = Node | string | number | null | undefined | false;

/// <tag attrs...>children</tag>. Attribute values of `false`/undefined are left out.
export function el(tag: string, attrs: Record<string, string | number | boolean | undefined> = {},
                   ...children: Child[]): HTMLElement {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    e.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    e.append(typeof c === "number" ? String(c) : c);
  }
  return e;
}

/// A labelled number input (value read with `num`).
export function numberInput(id: string, label: string, value: number, opts: {
  min?: number; max?: number; step?: number; unit?: string; title?: string;
} = {}): { row: HTMLElement; input: HTMLInputElement } {
  const input = el("input", {
    type: "number", id, name: id, value: String(value), step: opts.step ?? "any",
    min: opts.min, max: opts.max, "data-testid": id,
  }) as HTMLInputElement;
  const row = el("label", { class: "field", for: id, title: opts.title },
    el("span", { class: "field-label" }, label), input,
    opts.unit ? el("span", { class: "unit" }, opts.unit) : null);
  return { row, input };
}

/// The number in an input, or NaN (the server checks ranges and says why).
export function num(input: HTMLInputElement): number {
  return input.value.trim() === "" ? NaN : Number(input.value);
}

const exact = new WeakMap<HTMLInputElement, { shown: string; value: number }>();

/// Shows a server value in a field, rounded for the eye (`shown`), and keeps
/// the exact value: applying a form sends back what the server had for every
/// field nobody touched (1.0 m/s gusts stay 1.0, not 0.977 through knots).
export function showExact(input: HTMLInputElement, value: number, shown: string): void {
  input.value = shown;
  exact.set(input, { shown, value });
}

/// The server's exact value behind a field (undefined before the first showExact).
export function exactValue(input: HTMLInputElement): number | undefined {
  return exact.get(input)?.value;
}

/// True while the field still shows the server's value.
export function untouched(input: HTMLInputElement): boolean {
  const e = exact.get(input);
  return !!e && input.value === e.shown;
}

/// The field in wire units: the server's exact value while untouched, else
/// `fromShown` of what was typed.
export function readExact(input: HTMLInputElement, fromShown: (n: number) => number): number {
  const e = exact.get(input);
  if (e && input.value === e.shown) return e.value;
  return fromShown(num(input));
}

export function button(text: string, title: string, testid: string, onclick: () => void): HTMLButtonElement {
  const b = el("button", { title, "data-testid": testid }, text) as HTMLButtonElement;
  b.onclick = onclick;
  return b;
}

/// A titled panel with a body; returns [panel, body].
export function panel(title: string, testid: string): [HTMLElement, HTMLElement] {
  const body = el("div", { class: "panel-body" });
  const p = el("section", { class: "panel", "data-testid": testid }, el("h2", {}, title), body);
  return [p, body];
}
