// SessionFrame: the messages between the studio server and a session process (session_process.h)
// over their socket pair: a 5-byte header (u32 length, little-endian, then u8 kind) and `length`
// bytes. The child reads and writes them blocking (readFrame, writeFrame); the server through
// Asio with the same header (frameHeader, parseFrameHeader).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace deco {

enum class FrameKind : uint8_t {
  // Server → session.
  Start = 1,   // JSON: the session's configuration (session_process.cpp), the first frame
  Text = 2,    // a client text message (and, session → server, a text message for the client)
  Error = 3,   // JSON {message, field, request}: a client message refused before parsing
  Written = 4, // u64: how many bytes of the session's messages the WebSocket has written so far
  // Session → server.
  Binary = 5,   // a binary message (a scene update) for the client
  Journal = 6,  // JSON: the change of the session's journal (StudioSession::checkpoint)
  Alive = 7,    // empty: the session's thread is going round its loop
  Restored = 8, // empty: the restore the Start frame asked for is over (done or given up)
  Busy = 9,     // "1": a pattern fill or an export (of many steps, each in the budget) begins; "0": over
};

constexpr size_t kFrameHeaderBytes = 5;
constexpr size_t kMaxFrameBytes = size_t{1} << 30;

std::array<char, kFrameHeaderBytes> frameHeader(FrameKind kind, size_t length);
// Length and kind; nullopt for an unknown kind or a length over kMaxFrameBytes.
std::optional<std::pair<FrameKind, size_t>> parseFrameHeader(const char* header);

struct SessionFrame {
  FrameKind kind;
  std::string data;
};
// Blocking, whole frames (EINTR retried). writeFrame returns false when the peer is gone;
// readFrame nullopt at the end of the stream or on a bad header.
bool writeFrame(int fd, FrameKind kind, std::string_view data);
std::optional<SessionFrame> readFrame(int fd);

}  // namespace deco
