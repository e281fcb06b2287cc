// Address-event representation (AER) of a stereo pair of dynamic vision
// sensors: the events, the 64-bit words they travel in on AXI-Stream, and the
// documented event file (docs/EVENTS.md). Shared by the event sources, the
// spiking stereo network, the reference baseline and the metric.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stereovp::kernels::aer {

enum class Eye : std::uint8_t { left = 0, right = 1 };

/// Ground truth of an event whose scene disparity is not known (occluded, or no GT).
inline constexpr std::uint8_t kUnknownDisparity = 255;
/// The words carry 11-bit coordinates: sensors up to 2048 x 2048.
inline constexpr int kMaxSensorSize = 2048;

/// @brief One DVS event: pixel (x, y) of one eye changed its log intensity by
/// one contrast step at t, brighter (polarity 1, ON) or darker (0, OFF).
struct Event {
  std::uint64_t t_us = 0;
  std::uint16_t x = 0, y = 0;
  std::uint8_t polarity = 0;
  Eye eye = Eye::left;
  std::uint8_t gt = kUnknownDisparity;  ///< scene disparity at the pixel (event sources that know it)
  bool operator==(const Event& o) const {
    return t_us == o.t_us && x == o.x && y == o.y && polarity == o.polarity && eye == o.eye && gt == o.gt;
  }
};

/// @brief A filtered disparity event: left pixel (x, y) matched right pixel
/// (x - d, y) at t; it keeps the polarity of the coincidence that made it.
struct DisparityEvent {
  std::uint64_t t_us = 0;
  std::uint16_t x = 0, y = 0;
  std::uint8_t d = 0;
  std::uint8_t polarity = 0;
  bool operator==(const DisparityEvent& o) const {
    return t_us == o.t_us && x == o.x && y == o.y && d == o.d && polarity == o.polarity;
  }
};

/// Events in processing order: by time, left before right at equal times,
/// each eye in its own (readout) order. A stable sort keeps the last rule.
void sort_events(std::vector<Event>& events);

// ---- 64-bit stream words (one AXI-Stream beat each) -------------------------
//
//   [31:0]  t, microseconds (wraps after 2^32 us, 71.6 min)
//   [42:32] x          [53:43] y          [61:54] d (disparity events; 0 in DVS events)
//   [62]    polarity   [63]    control: 1 = not an event, see below
// Control words: bit 63 set, bits [61:54] the kind, [31:0] a time.
//   kind 0 END:  the stream's last word (with TLAST), after every event.
//   kind 1 TICK: the source's clock reached t: no event of this stream before t follows.
inline constexpr int kXShift = 32, kYShift = 43, kDShift = 54, kPolarityShift = 62, kControlShift = 63;
inline constexpr std::uint64_t kCoordMask = 0x7FF, kDMask = 0xFF;
inline constexpr std::uint64_t kKindEnd = 0, kKindTick = 1;

enum class WordKind { event, end, tick };

std::uint64_t event_word(const Event& e);
std::uint64_t disparity_word(const DisparityEvent& e);
std::uint64_t end_word(std::uint64_t t_us);
std::uint64_t tick_word(std::uint64_t t_us);

inline WordKind word_kind(std::uint64_t w) {
  if (!(w >> kControlShift)) return WordKind::event;
  return ((w >> kDShift) & kDMask) == kKindTick ? WordKind::tick : WordKind::end;
}
inline std::uint32_t word_time(std::uint64_t w) { return static_cast<std::uint32_t>(w); }
/// The event of a DVS word (eye given by the stream it came on; no ground truth).
Event word_event(std::uint64_t w, Eye eye);
DisparityEvent word_disparity(std::uint64_t w);

/// Little-endian bytes of words, and back (a byte count that is not a multiple of 8 throws).
std::vector<std::uint8_t> to_bytes(const std::vector<std::uint64_t>& words);
std::vector<std::uint64_t> from_bytes(const std::uint8_t* data, std::size_t size);

/// Disparity events of a word stream up to its END word (a dumped DDR buffer);
/// std::invalid_argument naming `what` when there is no END word or a word is
/// a DVS tick.
std::vector<DisparityEvent> read_disparity_stream(const std::vector<std::uint64_t>& words, const std::string& what);
/// The words of disparity events followed by END at the last event's time.
std::vector<std::uint64_t> disparity_stream(const std::vector<DisparityEvent>& events);

// ---- event files (docs/EVENTS.md) -------------------------------------------

/// @brief A recording of a stereo pair: sensor size, events in processing order.
struct Recording {
  int width = 0, height = 0;
  bool has_ground_truth = false;  ///< events carry `gt` (otherwise every gt reads unknown)
  std::vector<Event> events;
};

/// Writes the binary event file; std::runtime_error if it cannot.
void write_recording(const std::string& path, const Recording& r);
/// Reads and checks it; std::invalid_argument naming the file and, for a bad
/// event, its index and what is wrong.
Recording read_recording(const std::string& path);
/// The same from bytes already in memory (`what` names them in messages).
Recording parse_recording(const std::vector<std::uint8_t>& bytes, const std::string& what);

/// Reads a whole file; std::invalid_argument when it cannot.
std::vector<std::uint8_t> read_file(const std::string& path);
void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace stereovp::kernels::aer
