#include "platform/pgm.h"

#include <cctype>
#include <stdexcept>
#include <string>

namespace stereovp {

namespace {

// Netpbm header tokens: whitespace-separated, '#' comments to the end of a line.
struct HeaderReader {
    const std::vector<uint8_t>& f;
    std::size_t pos = 2;
    bool number(long& out) {
        for (;;) {
            while (pos < f.size() && std::isspace(f[pos])) ++pos;
            if (pos < f.size() && f[pos] == '#') {
                while (pos < f.size() && f[pos] != '\n') ++pos;
                continue;
            }
            break;
        }
        if (pos >= f.size() || !std::isdigit(f[pos])) return false;
        out = 0;
        while (pos < f.size() && std::isdigit(f[pos]) && out < 1000000) out = out * 10 + (f[pos++] - '0');
        return true;
    }
};

}  // namespace

std::optional<GreyImage> decode_pgm(std::vector<uint8_t>& file) {
    if (file.size() < 2 || file[0] != 'P' || file[1] != '5') return std::nullopt;
    HeaderReader h{file};
    long w = 0, ht = 0, maxval = 0;
    if (!h.number(w) || !h.number(ht) || !h.number(maxval) || h.pos >= file.size() || !std::isspace(file[h.pos]))
        return std::nullopt;
    if (maxval != 255 || w < 1 || ht < 1 || w > 65535 || ht > 65535) return std::nullopt;
    const std::size_t data = h.pos + 1;  // exactly one whitespace byte after maxval
    const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(ht);
    if (file.size() - data < bytes)
        throw std::runtime_error("PGM data is short: " + std::to_string(w) + "x" + std::to_string(ht) + " needs " +
                                 std::to_string(bytes) + " bytes, the file has " + std::to_string(file.size() - data));
    GreyImage img;
    img.width = static_cast<int>(w);
    img.height = static_cast<int>(ht);
    file.resize(data + bytes);
    file.erase(file.begin(), file.begin() + static_cast<long>(data));
    img.pixels = std::move(file);
    return img;
}

std::vector<uint8_t> encode_pgm(const GreyImage& image) {
    const std::string header = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    std::vector<uint8_t> out(header.begin(), header.end());
    out.insert(out.end(), image.pixels.begin(), image.pixels.end());
    return out;
}

}  // namespace stereovp
