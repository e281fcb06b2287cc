#include "models/kernels/aer.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace stereovp::kernels::aer {

namespace {

constexpr char kMagic[8] = {'S', 'V', 'P', 'E', 'V', 'T', '1', '\n'};
constexpr std::size_t kHeaderBytes = 24;
constexpr std::size_t kEventBytes = 16;
constexpr std::uint32_t kFlagGroundTruth = 1;

void put(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint64_t get(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint64_t{p[i]} << (8 * i);
  return v;
}

std::uint64_t coords(std::uint64_t x, std::uint64_t y) {
  return ((x & kCoordMask) << kXShift) | ((y & kCoordMask) << kYShift);
}

std::uint64_t control_word(std::uint64_t kind, std::uint64_t t_us) {
  return (std::uint64_t{1} << kControlShift) | (kind << kDShift) | (t_us & 0xFFFFFFFFu);
}

}  // namespace

void sort_events(std::vector<Event>& events) {
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.t_us != b.t_us ? a.t_us < b.t_us : a.eye < b.eye;
  });
}

std::uint64_t event_word(const Event& e) {
  return (e.t_us & 0xFFFFFFFFu) | coords(e.x, e.y) | (std::uint64_t{e.polarity & 1u} << kPolarityShift);
}

std::uint64_t disparity_word(const DisparityEvent& e) {
  return (e.t_us & 0xFFFFFFFFu) | coords(e.x, e.y) | (std::uint64_t{e.d} << kDShift) |
         (std::uint64_t{e.polarity & 1u} << kPolarityShift);
}

std::uint64_t end_word(std::uint64_t t_us) { return control_word(kKindEnd, t_us); }
std::uint64_t tick_word(std::uint64_t t_us) { return control_word(kKindTick, t_us); }

Event word_event(std::uint64_t w, Eye eye) {
  Event e;
  e.t_us = word_time(w);
  e.x = static_cast<std::uint16_t>((w >> kXShift) & kCoordMask);
  e.y = static_cast<std::uint16_t>((w >> kYShift) & kCoordMask);
  e.polarity = static_cast<std::uint8_t>((w >> kPolarityShift) & 1u);
  e.eye = eye;
  return e;
}

DisparityEvent word_disparity(std::uint64_t w) {
  DisparityEvent e;
  e.t_us = word_time(w);
  e.x = static_cast<std::uint16_t>((w >> kXShift) & kCoordMask);
  e.y = static_cast<std::uint16_t>((w >> kYShift) & kCoordMask);
  e.d = static_cast<std::uint8_t>((w >> kDShift) & kDMask);
  e.polarity = static_cast<std::uint8_t>((w >> kPolarityShift) & 1u);
  return e;
}

std::vector<std::uint8_t> to_bytes(const std::vector<std::uint64_t>& words) {
  std::vector<std::uint8_t> out;
  out.reserve(words.size() * 8);
  for (std::uint64_t w : words) put(out, w, 8);
  return out;
}

std::vector<std::uint64_t> from_bytes(const std::uint8_t* data, std::size_t size) {
  if (size % 8) throw std::invalid_argument("a word stream is a whole number of 8-byte words, not " +
                                            std::to_string(size) + " bytes");
  std::vector<std::uint64_t> words(size / 8);
  for (std::size_t i = 0; i < words.size(); ++i) words[i] = get(data + 8 * i, 8);
  return words;
}

std::vector<DisparityEvent> read_disparity_stream(const std::vector<std::uint64_t>& words, const std::string& what) {
  std::vector<DisparityEvent> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    switch (word_kind(words[i])) {
      case WordKind::end: return out;
      case WordKind::tick:
        throw std::invalid_argument(what + ": word " + std::to_string(i) + " is a TICK, not a disparity event");
      case WordKind::event: out.push_back(word_disparity(words[i])); break;
    }
  }
  throw std::invalid_argument(what + ": no END word in its " + std::to_string(words.size()) +
                              " words (not a disparity event stream, or cut short)");
}

std::vector<std::uint64_t> disparity_stream(const std::vector<DisparityEvent>& events) {
  std::vector<std::uint64_t> words;
  words.reserve(events.size() + 1);
  for (const DisparityEvent& e : events) words.push_back(disparity_word(e));
  words.push_back(end_word(events.empty() ? 0 : events.back().t_us));
  return words;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot open '" + path + "'");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::invalid_argument("cannot read '" + path + "'");
  return bytes;
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void write_recording(const std::string& path, const Recording& r) {
  std::vector<std::uint8_t> out(kMagic, kMagic + sizeof kMagic);
  out.reserve(kHeaderBytes + r.events.size() * kEventBytes);
  put(out, static_cast<std::uint64_t>(r.width), 2);
  put(out, static_cast<std::uint64_t>(r.height), 2);
  put(out, r.has_ground_truth ? kFlagGroundTruth : 0, 4);
  put(out, r.events.size(), 8);
  for (const Event& e : r.events) {
    put(out, e.t_us, 8);
    put(out, e.x, 2);
    put(out, e.y, 2);
    put(out, e.polarity, 1);
    put(out, static_cast<std::uint8_t>(e.eye), 1);
    put(out, r.has_ground_truth ? e.gt : kUnknownDisparity, 1);
    put(out, 0, 1);
  }
  write_file(path, out);
}

Recording parse_recording(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(what + ": " + why); };
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    fail("not a stereovp event file (no SVPEVT1 header; docs/EVENTS.md)");
  Recording r;
  r.width = static_cast<int>(get(&bytes[8], 2));
  r.height = static_cast<int>(get(&bytes[10], 2));
  const std::uint64_t flags = get(&bytes[12], 4), count = get(&bytes[16], 8);
  r.has_ground_truth = flags & kFlagGroundTruth;
  if (r.width < 1 || r.height < 1 || r.width > kMaxSensorSize || r.height > kMaxSensorSize)
    fail("sensor size " + std::to_string(r.width) + "x" + std::to_string(r.height) + " is outside 1..2048");
  if (flags & ~std::uint64_t{kFlagGroundTruth}) fail("unknown flags " + std::to_string(flags));
  if ((bytes.size() - kHeaderBytes) / kEventBytes != count || (bytes.size() - kHeaderBytes) % kEventBytes)
    fail("header says " + std::to_string(count) + " events, the file holds " +
         std::to_string(bytes.size() - kHeaderBytes) + " bytes of them (16 each)");
  r.events.resize(count);
  std::uint64_t last_t = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint8_t* p = &bytes[kHeaderBytes + i * kEventBytes];
    Event& e = r.events[i];
    e.t_us = get(p, 8);
    e.x = static_cast<std::uint16_t>(get(p + 8, 2));
    e.y = static_cast<std::uint16_t>(get(p + 10, 2));
    e.polarity = p[12];
    const std::uint8_t eye = p[13];
    e.gt = r.has_ground_truth ? p[14] : kUnknownDisparity;
    const std::string at = "event " + std::to_string(i) + ": ";
    if (e.x >= r.width || e.y >= r.height)
      fail(at + "pixel (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ") is outside the sensor");
    if (e.polarity > 1 || eye > 1) fail(at + "polarity and eye must be 0 or 1");
    if (e.t_us < last_t) fail(at + "time " + std::to_string(e.t_us) + " us is before the previous event's");
    if (e.t_us > 0xFFFFFFFFu) fail(at + "time " + std::to_string(e.t_us) + " us does not fit the 32-bit stream time");
    e.eye = static_cast<Eye>(eye);
    last_t = e.t_us;
  }
  return r;
}

Recording read_recording(const std::string& path) { return parse_recording(read_file(path), path); }

}  // namespace stereovp::kernels::aer
