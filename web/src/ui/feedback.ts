// What the instructor sees after pressing a button: "applying…", then a
// green tick or the server's reason in red next to the control, plus a toast
// and a line in the event log. The server is the judge of every value; the
// console never pretends a refused command worked.
import { ErrorCode } from "../gen/coxswain_pb.ts";
import type { Connection, Outcome } from "../net/connection.ts";
import type { Store } from "../model/store.ts";
import { el } from "./dom.ts";

export class Feedback {
  private toasts: HTMLElement;

  constructor(private readonly store: Store) {
    this.toasts = el("div", { class: "toasts", "data-testid": "toasts", "aria-live": "polite" });
    document.body.append(this.toasts);
  }

  toast(text: string, kind: "ok" | "refused" | "info"): void {
    const t = el("div", { class: `toast ${kind}`, "data-testid": `toast-${kind}` }, text);
    this.toasts.append(t);
    window.setTimeout(() => t.classList.add("fade"), kind === "refused" ? 7000 : 2500);
    window.setTimeout(() => t.remove(), kind === "refused" ? 8000 : 3500);
    while (this.toasts.childElementCount > 5) this.toasts.firstElementChild?.remove();
  }

  /// Sends a command and reports its outcome in `status` (a small element by
  /// the control), a toast and the log. Resolves with the outcome.
  async run(conn: Connection, what: string, status: HTMLElement | null,
            send: (c: Connection) => Promise<Outcome>): Promise<Outcome> {
    if (status) {
      status.className = "status pending";
      status.textContent = "applying…";
    }
    const o = await send(conn);
    if (o.ok) {
      if (status) {
        status.className = "status ok";
        status.textContent = `✓ ${what} applied`;
      }
      this.toast(`${what}: applied`, "ok");
    } else {
      const why = refusalText(o);
      if (status) {
        status.className = "status refused";
        status.textContent = `✗ ${why}`;
      }
      this.toast(`${what} refused: ${why}`, "refused");
      this.store.log({ simTime: this.store.state?.simTimeS ?? 0, who: "server", what: `${what} refused`,
                       oldValue: "", newValue: why, kind: "refused" });
    }
    return o;
  }
}

export function refusalText(o: { code: ErrorCode; reason: string }): string {
  const name: Partial<Record<ErrorCode, string>> = {
    [ErrorCode.ERROR_UNAUTHORISED]: "not allowed",
    [ErrorCode.ERROR_OUT_OF_RANGE]: "out of range",
    [ErrorCode.ERROR_NOT_FOUND]: "not found",
    [ErrorCode.ERROR_INVALID]: "invalid",
  };
  const head = name[o.code];
  return head ? `${head}: ${o.reason}` : o.reason || "refused";
}
