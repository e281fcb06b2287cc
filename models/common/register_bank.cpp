#include "models/common/register_bank.h"

#include <algorithm>
#include <stdexcept>

namespace stereovp {

RegisterBank::RegisterBank(std::string name, const RegisterSpec* specs, std::size_t count, ReservedOffsets reserved)
    : name_(std::move(name)), reserved_(reserved) {
    for (std::size_t i = 0; i < count; ++i) {
        for (uint32_t e = 0; e < specs[i].count; ++e) slots_.push_back({&specs[i], e, specs[i].reset, ~uint64_t{0}, specs[i].reset, {}, {}});
    }
    auto address = [](const Slot& s) { return uint64_t{s.spec->offset} + uint64_t{s.index} * s.spec->stride; };
    std::sort(slots_.begin(), slots_.end(), [&](const Slot& a, const Slot& b) { return address(a) < address(b); });
}

void RegisterBank::reset() {
    for (auto& s : slots_) {
        s.value = s.spec->reset;
        begin_instant(s, true);
    }
}

const RegisterBank::Slot* RegisterBank::find(uint64_t offset) const {
    const uint64_t aligned = offset & ~uint64_t{3};
    auto it = std::lower_bound(slots_.begin(), slots_.end(), aligned, [](const Slot& s, uint64_t a) {
        return uint64_t{s.spec->offset} + uint64_t{s.index} * s.spec->stride < a;
    });
    if (it == slots_.end() || uint64_t{it->spec->offset} + uint64_t{it->index} * it->spec->stride != aligned)
        return nullptr;
    return &*it;
}

RegisterBank::Slot* RegisterBank::find(uint64_t offset) {
    return const_cast<Slot*>(static_cast<const RegisterBank*>(this)->find(offset));
}

const RegisterBank::Slot& RegisterBank::slot(uint32_t spec_offset, uint32_t index) const {
    for (const auto& s : slots_)
        if (s.spec->offset == spec_offset && s.index == index) return s;
    throw std::logic_error(name_ + ": no register at offset " + std::to_string(spec_offset));
}

RegisterBank::Slot& RegisterBank::slot(uint32_t spec_offset, uint32_t index) {
    return const_cast<Slot&>(static_cast<const RegisterBank*>(this)->slot(spec_offset, index));
}

uint32_t RegisterBank::get(uint32_t spec_offset, uint32_t index) const { return slot(spec_offset, index).value; }
// The device's own value overrides this instant's changes as well.
void RegisterBank::set(uint32_t spec_offset, uint32_t value, uint32_t index) {
    Slot& s = slot(spec_offset, index);
    s.value = value;
    begin_instant(s, true);
}

void RegisterBank::set_bits(uint32_t spec_offset, uint32_t bits, uint32_t index) {
    change(slot(spec_offset, index), {bits, bits, 0}, true);
}

void RegisterBank::clear_bits(uint32_t spec_offset, uint32_t bits, uint32_t index) {
    change(slot(spec_offset, index), {bits, 0, 0}, true);
}

RegisterBank::Change RegisterBank::Change::then(const Change& next) const {
    // Bits `next` assigns take its value; bits only this one assigns, this
    // value toggled by `next`; the rest toggle by both.
    Change c;
    c.assign = assign | next.assign;
    c.value = (next.assign & (next.value ^ next.toggle)) | (assign & ~next.assign & (value ^ toggle ^ next.toggle));
    c.toggle = (toggle ^ next.toggle) & ~c.assign;
    return c;
}

void RegisterBank::begin_instant(Slot& s, bool restart) {
    const uint64_t now = now_ ? now_() : s.instant + 1;
    if (now == s.instant && !restart) return;
    s.instant = now;
    s.start = s.value;
    s.hw = s.bus = Change{};
}

// Software-first bits change in call order: a hardware change after a bus
// access at its instant is taken as its consequence (a zero-time reaction,
// such as a refused start clearing AP_START), which in RTL is a later cycle.
void RegisterBank::change(Slot& s, const Change& c, bool by_hardware) {
    begin_instant(s);
    const uint32_t in_order = c.apply(s.value);
    (by_hardware ? s.hw : s.bus) = (by_hardware ? s.hw : s.bus).then(c);
    const uint32_t hw_first = s.spec->hw_first;
    s.value = (in_order & ~hw_first) | (s.hw.apply(s.bus.apply(s.start)) & hw_first);
}

void RegisterBank::on_write(uint32_t spec_offset, WriteHook hook) {
    write_hooks_.emplace_back(slot(spec_offset, 0).spec, std::move(hook));
}

void RegisterBank::on_read(uint32_t spec_offset, ReadHook hook) {
    read_hooks_.push_back({slot(spec_offset, 0).spec, std::move(hook), false});
}

void RegisterBank::on_read_view(uint32_t spec_offset, ReadHook hook) {
    read_hooks_.push_back({slot(spec_offset, 0).spec, std::move(hook), true});
}

namespace {
// Byte-lane mask and shifted data for an access of `length` bytes at `offset`.
bool lanes(uint64_t offset, unsigned length, uint32_t& mask, unsigned& shift) {
    if (length != 1 && length != 2 && length != 4) return false;
    shift = static_cast<unsigned>(offset & 3) * 8;
    if (shift / 8 + length > 4 || (offset % length) != 0) return false;
    mask = (length == 4 ? 0xFFFFFFFFu : ((1u << (length * 8)) - 1)) << shift;
    return true;
}

bool double_word(uint64_t offset, unsigned length) { return length == 8 && offset % 8 == 0; }
}  // namespace

RegisterBank::Status RegisterBank::read(uint64_t offset, uint8_t* data, unsigned length) {
    return read_words(offset, data, length, false);
}

RegisterBank::Status RegisterBank::peek(uint64_t offset, uint8_t* data, unsigned length) {
    return read_words(offset, data, length, true);
}

RegisterBank::Status RegisterBank::write(uint64_t offset, const uint8_t* data, unsigned length) {
    if (!double_word(offset, length)) return write_word(offset, data, length);
    const Status low = write_word(offset, data, 4);
    return low == Status::ok ? write_word(offset + 4, data + 4, 4) : low;
}

RegisterBank::Status RegisterBank::read_words(uint64_t offset, uint8_t* data, unsigned length, bool peek) {
    if (!double_word(offset, length)) return read_word(offset, data, length, peek);
    const Status low = read_word(offset, data, 4, peek);
    return low == Status::ok ? read_word(offset + 4, data + 4, 4, peek) : low;
}

RegisterBank::Status RegisterBank::read_word(uint64_t offset, uint8_t* data, unsigned length, bool peek) {
    uint32_t mask;
    unsigned shift;
    if (!lanes(offset, length, mask, shift)) return Status::bad_size;
    Slot* s = find(offset);
    if (!s) {
        if (reserved_ == ReservedOffsets::error) return Status::unmapped;
        std::fill(data, data + length, uint8_t{0});
        return Status::ok;
    }
    for (auto& h : read_hooks_)
        if (h.spec == s->spec && (h.view || !peek)) h.hook(s->index);
    if (!peek) begin_instant(*s);
    const uint32_t visible = s->value & ~s->spec->wo;
    if (!peek) {
        // The rc bits returned are consumed; the instant's later changes start from here.
        s->value &= ~s->spec->rc;
        begin_instant(*s, true);
    }
    const uint32_t lane_value = (visible & mask) >> shift;
    for (unsigned i = 0; i < length; ++i) data[i] = static_cast<uint8_t>(lane_value >> (8 * i));
    return Status::ok;
}

RegisterBank::Status RegisterBank::write_word(uint64_t offset, const uint8_t* data, unsigned length) {
    uint32_t mask;
    unsigned shift;
    if (!lanes(offset, length, mask, shift)) return Status::bad_size;
    Slot* s = find(offset);
    if (!s) return reserved_ == ReservedOffsets::error ? Status::unmapped : Status::ok;
    uint32_t raw = 0;
    for (unsigned i = 0; i < length; ++i) raw |= uint32_t{data[i]} << (8 * i);
    const uint32_t written = (raw << shift) & mask;
    const RegisterSpec& sp = *s->spec;
    const uint32_t old = s->value;
    const uint32_t stored = (sp.rw | sp.wo) & mask;
    change(*s, {stored | (written & (sp.w1c | sp.w1s)), (written & (stored | sp.w1s)), written & sp.tow}, false);
    for (auto& [spec, hook] : write_hooks_)
        if (spec == s->spec) hook(s->index, old, written);
    return Status::ok;
}

}  // namespace stereovp
