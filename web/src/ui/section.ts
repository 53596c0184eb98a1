// One group of controls with an Apply button and a status line: the shape of
// every form in the console. It knows when the instructor has edited a field
// (then the live State stops overwriting it until the change is applied or
// reverted), and it disables itself for observers.
import { el } from "./dom.ts";

export class Section {
  readonly root: HTMLFieldSetElement;
  readonly status: HTMLElement;
  readonly apply: HTMLButtonElement;
  private dirty = false;

  constructor(title: string, testid: string, rows: HTMLElement[], applyLabel: string, onApply: () => void,
              extra: HTMLElement[] = []) {
    this.status = el("span", { class: "status", "data-testid": `${testid}-status` });
    this.apply = el("button", { class: "apply", "data-testid": `${testid}-apply` }, applyLabel) as HTMLButtonElement;
    const revert = el("button", { class: "revert", title: "Show the server's current values again" }, "Revert") as HTMLButtonElement;
    this.root = el("fieldset", { class: "section", "data-testid": testid },
      el("legend", {}, title), ...rows, el("div", { class: "actions" }, this.apply, revert, ...extra, this.status)) as HTMLFieldSetElement;
    this.apply.onclick = (e) => {
      e.preventDefault();
      onApply();
    };
    revert.onclick = (e) => {
      e.preventDefault();
      this.dirty = false;
      this.status.textContent = "";
    };
    this.root.addEventListener("input", () => { this.dirty = true; });
    this.root.addEventListener("keydown", (e) => {
      if (e.key === "Enter" && (e.target as HTMLElement).tagName === "INPUT") {
        e.preventDefault();
        onApply();
      }
    });
  }

  /// Fills the fields from the server's state unless the instructor is editing them.
  fill(fn: () => void): void {
    const a = document.activeElement;
    const editing = !!a && this.root.contains(a) && (a.tagName === "INPUT" || a.tagName === "SELECT");
    if (this.dirty || editing) return;
    fn();
  }

  /// After an applied change, let the State drive the fields again.
  applied(ok: boolean): void {
    if (ok) this.dirty = false;
  }

  setEnabled(on: boolean): void {
    this.root.disabled = !on;
  }
}
