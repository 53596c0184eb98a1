// The event log: every change the server announced (who, what, when,
// old -> new), and every refusal this console got, newest first.
import type { LoggedEvent, Store } from "../model/store.ts";
import { el, panel } from "./dom.ts";
import { clock } from "./format.ts";

export class EventsPanel {
  readonly root: HTMLElement;
  private list: HTMLElement;

  constructor(store: Store) {
    const [p, body] = panel("Events", "events");
    this.root = p;
    this.list = el("ol", { class: "events", "data-testid": "events-list", reversed: true });
    body.append(this.list);
    store.subscribeEvents((e) => this.add(e));
  }

  private add(e: LoggedEvent): void {
    const change = e.oldValue || e.newValue ? `${e.oldValue ? `${e.oldValue} → ` : ""}${e.newValue}` : "";
    this.list.prepend(el("li", { class: e.kind },
      el("span", { class: "t" }, clock(e.simTime)), el("b", {}, e.what), " ",
      el("span", { class: "who" }, e.who), change ? el("div", { class: "change" }, change) : null));
    while (this.list.childElementCount > 300) this.list.lastElementChild?.remove();
  }
}
