// The console's link to coxswain-server: one WebSocket to /ws on the port
// that served the page, carrying the wire protocol exactly as the TCP clients
// do (docs/protocol.md "WebSocket"): one binary message = one serialised
// ClientMessage / ServerMessage. Hello first; the server answers Welcome or
// Refused. Reconnects by itself with a growing delay (0.5 s .. 5 s) when the
// server goes away, and says so; a refused token stops it (retrying would be
// refused again).
import { create, fromBinary, toBinary, type MessageInitShape } from "@bufbuild/protobuf";
import {
  ClientMessageSchema,
  CommandSchema,
  ErrorCode,
  RefusalCode,
  Role,
  ServerMessageSchema,
  type ChannelFrame,
  type ChannelList,
  type CommandResult,
  type DebriefJobs,
  type RecordingList,
  type ResultList,
  type Event as WireEvent,
  type Refused,
  type State,
  type Welcome,
} from "../gen/coxswain_pb.ts";
import { kProtocolVersion } from "../gen/version.ts";
import { stats } from "../model/store.ts";

export type LinkStatus = "connecting" | "open" | "reconnecting" | "refused" | "stopped";

export interface Login {
  role: Role.INSTRUCTOR | Role.OBSERVER;
  token: string;      // instructor only
  identity: string;   // who is at the console, for the event log
}

export interface Handlers {
  status(status: LinkStatus, detail: string): void;
  welcome(w: Welcome): void;
  refused(r: Refused): void;
  state(s: State): void;
  event(e: WireEvent): void;
  channelList(l: ChannelList): void;
  channelFrame(f: ChannelFrame): void;
  recordingList(l: RecordingList): void;
  debriefJobs?(l: DebriefJobs): void;
  resultList(l: ResultList): void;
  /// An Error the server sent that answers no command (or a refused one).
  error(code: ErrorCode, reason: string): void;
}

/// What a command came back with: applied, or refused and why.
export interface Outcome {
  ok: boolean;
  code: ErrorCode;
  reason: string;
  result?: CommandResult;
}

type CommandBody = MessageInitShape<typeof CommandSchema>["cmd"];

const kMinDelayMs = 500;
const kMaxDelayMs = 5000;
const kCommandTimeoutMs = 10000;

export class Connection {
  private ws: WebSocket | null = null;
  private delayMs = kMinDelayMs;
  private timer: number | undefined;
  private nextRequest = 1n;
  private pending = new Map<bigint, { resolve: (o: Outcome) => void; timer: number }>();
  private stopped = false;
  private admitted = false;
  welcome: Welcome | null = null;

  constructor(
    private readonly url: string,
    private readonly login: Login,
    private readonly on: Handlers,
  ) {}

  start(): void {
    this.stopped = false;
    this.open();
  }

  /// Closes the link for good (logout).
  stop(): void {
    this.stopped = true;
    window.clearTimeout(this.timer);
    this.ws?.close(1000, "logout");
    this.ws = null;
    this.failPending("disconnected");
    this.on.status("stopped", "logged out");
  }

  get role(): Role {
    return this.welcome?.role ?? Role.UNSPECIFIED;
  }

  get isOpen(): boolean {
    return this.admitted && this.ws?.readyState === WebSocket.OPEN;
  }

  send(body: MessageInitShape<typeof ClientMessageSchema>["body"]): boolean {
    if (!this.ws || this.ws.readyState !== WebSocket.OPEN) return false;
    this.ws.send(toBinary(ClientMessageSchema, create(ClientMessageSchema, { body })));
    return true;
  }

  /// Sends an instructor command; resolves with the server's CommandResult or
  /// Error (never rejects). The server checks every value and the role.
  command(cmd: CommandBody): Promise<Outcome> {
    const requestId = this.nextRequest++;
    return new Promise((resolve) => {
      if (!this.isOpen) {
        resolve({ ok: false, code: ErrorCode.ERROR_UNSPECIFIED, reason: "not connected to the server" });
        return;
      }
      const timer = window.setTimeout(() => {
        this.pending.delete(requestId);
        resolve({ ok: false, code: ErrorCode.ERROR_UNSPECIFIED, reason: "no answer from the server in 10 s" });
      }, kCommandTimeoutMs);
      this.pending.set(requestId, { resolve, timer });
      this.send({ case: "command", value: create(CommandSchema, { requestId, cmd }) });
    });
  }

  private open(): void {
    this.admitted = false;
    this.on.status(this.welcome ? "reconnecting" : "connecting", this.url);
    const ws = new WebSocket(this.url);
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => {
      this.send({
        case: "hello",
        value: {
          protocolVersion: kProtocolVersion,
          role: this.login.role,
          token: this.login.role === Role.INSTRUCTOR ? this.login.token : "",
          identity: this.login.identity,
          software: "coxswain-console 0.1.0",
        },
      });
    };
    ws.onmessage = (ev: MessageEvent) => {
      if (!(ev.data instanceof ArrayBuffer)) return;
      let m;
      const t0 = performance.now();
      try {
        m = fromBinary(ServerMessageSchema, new Uint8Array(ev.data));
        if (m.body.case === "state") {
          stats.decode.add(performance.now() - t0);
          stats.lastStateBytes = new Uint8Array(ev.data);
        }
      } catch (e) {
        this.on.error(ErrorCode.ERROR_MALFORMED_FRAME, `the server sent a message this console cannot read: ${e}`);
        return;
      }
      this.dispatch(m.body);
    };
    ws.onclose = (ev: CloseEvent) => {
      if (this.ws !== ws) return;
      this.ws = null;
      this.admitted = false;
      this.failPending("the connection closed before the server answered");
      if (this.stopped) return;
      const why = ev.reason || `code ${ev.code}`;
      this.on.status("reconnecting", `server gone (${why}); retrying in ${(this.delayMs / 1000).toFixed(1)} s`);
      this.timer = window.setTimeout(() => this.open(), this.delayMs);
      this.delayMs = Math.min(kMaxDelayMs, this.delayMs * 2);
    };
  }

  private dispatch(body: ReturnType<typeof fromBinary<typeof ServerMessageSchema>>["body"]): void {
    switch (body.case) {
      case "welcome":
        this.welcome = body.value;
        this.admitted = true;
        this.delayMs = kMinDelayMs;
        this.on.welcome(body.value);
        this.on.status("open", body.value.server);
        this.send({ case: "listChannels", value: {} });
        this.send({ case: "listRecordings", value: {} });
        break;
      case "refused": {
        const r = body.value;
        this.stopped = r.code === RefusalCode.REFUSAL_BAD_TOKEN || r.code === RefusalCode.REFUSAL_VERSION || r.code === RefusalCode.REFUSAL_BAD_HELLO;
        this.on.refused(r);
        this.on.status(this.stopped ? "refused" : "reconnecting", r.reason);
        break;
      }
      case "state":
        this.on.state(body.value);
        break;
      case "event":
        this.on.event(body.value);
        break;
      case "result":
        this.settle(body.value.requestId, {
          ok: body.value.ok,
          code: body.value.code,
          reason: body.value.reason,
          result: body.value,
        });
        break;
      case "error":
        if (!this.settle(body.value.requestId, { ok: false, code: body.value.code, reason: body.value.reason })) {
          this.on.error(body.value.code, body.value.reason);
        }
        break;
      case "channelList":
        this.on.channelList(body.value);
        break;
      case "channelFrame":
        this.on.channelFrame(body.value);
        break;
      case "recordingList":
        this.on.recordingList(body.value);
        break;
      case "debriefJobs":
        this.on.debriefJobs?.(body.value);
        break;
      case "resultList":
        this.on.resultList(body.value);
        break;
      default:
        break;
    }
  }

  private settle(requestId: bigint, o: Outcome): boolean {
    const p = requestId ? this.pending.get(requestId) : undefined;
    if (!p) return false;
    window.clearTimeout(p.timer);
    this.pending.delete(requestId);
    p.resolve(o);
    return true;
  }

  private failPending(reason: string): void {
    for (const [, p] of this.pending) {
      window.clearTimeout(p.timer);
      p.resolve({ ok: false, code: ErrorCode.ERROR_UNSPECIFIED, reason });
    }
    this.pending.clear();
  }
}

// Timer-resolution-proof decode cost for the benchmark: many decodes in one timing.
stats.decodeLoop = (n: number): number => {
  const b = stats.lastStateBytes;
  if (!b) return NaN;
  const t0 = performance.now();
  for (let i = 0; i < n; i++) fromBinary(ServerMessageSchema, b);
  return (performance.now() - t0) / n;
};

