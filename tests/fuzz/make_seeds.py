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
for name, data in seeds.items():
    path = os.path.join(here, "corpus", name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds written")
