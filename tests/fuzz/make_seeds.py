#!/usr/bin/python3
"""Writes the hand-made seeds of the session, frames and http fuzzers into
corpus/ (protobuf encoded by hand: no protobuf module needed). Run once;
the files are committed. Field numbers from protocol/coxswain.proto."""
import os, struct

here = os.path.dirname(os.path.abspath(__file__))

def varint(n):
    out = b""
    while True:
        b = n & 0x7f
        n >>= 7
        out += bytes([b | (0x80 if n else 0)])
        if not n:
            return out

def field(num, wire, payload):
    key = varint((num << 3) | wire)
    if wire == 0:
        return key + varint(payload)
    if wire == 1:
        return key + struct.pack("<d", payload)
    return key + varint(len(payload)) + payload

def msg(num, body):           # ClientMessage{body}
    return field(num, 2, body)

def frame(payload):
    return struct.pack(">I", len(payload)) + payload

def hello(role, identity=b"", token=b"", boat_name=b""):
    b = field(1, 0, 1) + field(2, 0, role) + field(5, 2, identity)
    if token:
        b += field(3, 2, token)
    if boat_name:
        b += field(4, 2, field(2, 2, boat_name))
    return msg(1, b)

INSTRUCTOR, TRAINEE, CHANNEL, OBSERVER = 1, 2, 3, 4
wind = field(1, 0, 7) + field(10, 2, field(1, 1, 12.5) + field(2, 1, 270.0))
pause = field(1, 0, 8) + field(14, 2, b"")
controls = field(2, 1, 0.5) + field(3, 0, 1) + field(4, 1, -10.0)
chframe = field(1, 2, b"cam-0") + field(2, 0, 1) + field(7, 2, b"\xff\xd8\xff\xe0JFIF")
seeds = {
    "session/instructor_wind": frame(hello(INSTRUCTOR, b"ines", b"fuzz-token")) + frame(msg(3, wind)) + frame(msg(3, pause)),
    "session/trainee_controls": frame(hello(TRAINEE, b"tess", boat_name=b"red")) + frame(msg(2, controls)) * 3,
    "session/channel_frame": frame(hello(CHANNEL, b"cam")) + frame(msg(5, chframe)) + frame(msg(7, b"")),
    "session/observer_lists": frame(hello(OBSERVER, b"olga")) + frame(msg(6, field(1, 2, b"cam-0"))) +
                              frame(msg(8, b"")) + frame(msg(30, b"")) + frame(msg(40, b"")) + frame(msg(4, field(1, 0, 42))),
    "session/no_hello": frame(msg(3, pause)),
    "frames/two": frame(hello(OBSERVER, b"a")) + frame(msg(4, b"")),
    "frames/oversized": struct.pack(">I", 1 << 30) + b"x",
    "http/get_index": b"GET / HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n",
    "http/range": b"GET /recordings/a.coxrec HTTP/1.1\r\nHost: h\r\nRange: bytes=100-599\r\nCookie: a=b; cox_token=fuzz-token\r\n\r\n",
    "http/ws": b"GET /ws HTTP/1.1\r\nHost: h:1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nOrigin: http://h:1\r\n"
               b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n",
    "http/traversal": b"GET /assets/..%2f..%2fetc/passwd HTTP/1.1\r\nHost: h\r\nAuthorization: Bearer x\r\n\r\n",
    "http/station": b"GET /screens/red?group=a,b HTTP/1.1\r\nHost: h\r\n\r\n",
    "recording/header_only": b"COXREC\x00\x01",
}

def ws(opcode, payload, fin=True, masked=True, rsv=0, key=b"\x37\xfa\x21\x3d", wide=None):
    """One client WebSocket frame (RFC 6455 5.2): masked unless told not."""
    b0 = (0x80 if fin else 0) | (rsv << 4) | opcode
    n = len(payload)
    m = 0x80 if masked else 0
    if wide == 64 or n > 0xffff:
        head = bytes([b0, m | 127]) + struct.pack(">Q", n)
    elif wide == 16 or n > 125:
        head = bytes([b0, m | 126]) + struct.pack(">H", n)
    else:
        head = bytes([b0, m | n])
    if not masked:
        return head + payload
    return head + key + bytes(c ^ key[i % 4] for i, c in enumerate(payload))

BIN, TEXT, CONT, CLOSE, PING, PONG = 2, 1, 0, 8, 9, 10
obs = hello(OBSERVER, b"olga")
ins = hello(INSTRUCTOR, b"ines", b"fuzz-token")
seeds.update({
    "websocket/observer_ping_close": ws(BIN, obs) + ws(PING, b"hi") + ws(BIN, msg(4, field(1, 0, 7))) +
                                     ws(CLOSE, struct.pack(">H", 1000) + b"bye"),
    "websocket/instructor_fragmented": ws(BIN, ins) + ws(BIN, msg(3, wind)[:5], fin=False) +
                                       ws(PING, b"") + ws(CONT, msg(3, wind)[5:]) + ws(CLOSE, struct.pack(">H", 1001)),
    "websocket/trainee_controls_wide": ws(BIN, hello(TRAINEE, b"tess", boat_name=b"red")) +
                                       ws(BIN, msg(2, controls), wide=16) + ws(BIN, msg(2, controls), wide=64),
    "websocket/text_message": ws(BIN, obs) + ws(TEXT, b"{\"hello\": 1}"),
    "websocket/unmasked": ws(BIN, obs, masked=False),
    "websocket/rsv_and_reserved_opcode": ws(BIN, obs, rsv=4) + ws(3, b"x") + ws(11, b"y"),
    "websocket/fragmented_control": ws(PING, b"a", fin=False) + ws(CONT, b"b"),
    "websocket/oversized_length": bytes([0x82, 0xff]) + struct.pack(">Q", (1 << 63) - 1) + b"\0\0\0\0",
    "websocket/over_cap": ws(BIN, obs) + ws(BIN, msg(5, chframe + field(7, 2, b"j" * 5000))),
    "websocket/bad_close_codes": ws(BIN, obs) + ws(CLOSE, struct.pack(">H", 1005)) + ws(CLOSE, b"\x03"),
    "websocket/close_1_byte": ws(CLOSE, b"\x03"),
    "websocket/continuation_first": ws(CONT, b"zz") + ws(BIN, obs),
    "websocket/channel_frame": ws(BIN, hello(CHANNEL, b"cam")) + ws(BIN, msg(5, chframe)) + ws(PONG, b"p"),
})
for name, data in seeds.items():
    path = os.path.join(here, "corpus", name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds written")
