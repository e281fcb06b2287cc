#include "models/debug/register_map.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>

namespace stereovp {

RegisterMap::RegisterMap(const nlohmann::json& config) {
    for (const auto& c : config.at("components")) {
        std::vector<const nlohmann::json*> regions;
        for (const auto& r : c.at("regions"))
            if (r.at("registers").get<bool>()) regions.push_back(&r);
        const std::string type = c.at("type");
        for (const auto* r : regions) {
            const std::string window = r->at("name");
            const regs::WindowRegisters* table = nullptr;
            for (const auto& w : regs::windows)
                if (type == w.type && window == w.window) table = &w;
            const std::string label = regions.size() == 1 ? c.at("name").get<std::string>()
                                                           : c.at("name").get<std::string>() + "." + window;
            windows_.push_back({label, r->at("base").get<uint64_t>(), r->at("size").get<uint64_t>(), table});
        }
    }
}

const RegisterMap::Window* RegisterMap::window_at(uint64_t address) const {
    for (const auto& w : windows_)
        if (address >= w.base && address - w.base < w.size) return &w;
    return nullptr;
}

std::vector<const RegisterMap::Window*> RegisterMap::windows_of(const std::string& name) const {
    std::vector<const Window*> out;
    for (const auto& w : windows_)
        if (w.label == name || w.label.rfind(name + ".", 0) == 0) out.push_back(&w);
    return out;
}

std::string RegisterMap::name(uint64_t address) const {
    const Window* w = window_at(address);
    if (!w) return "";
    const uint64_t offset = address - w->base;
    if (w->registers) {
        for (std::size_t i = 0; i < w->registers->count; ++i) {
            const RegisterSpec& r = w->registers->registers[i];
            const uint64_t span = uint64_t{r.count > 1 ? r.stride : 4u} * (r.count > 1 ? r.count : 1);
            if (offset < r.offset || offset - r.offset >= span) continue;
            const uint64_t rel = offset - r.offset;
            std::string n = w->label + "." + r.name;
            if (r.count > 1) n += "[" + std::to_string(rel / r.stride) + "]";
            if (rel % 4) n += "+" + std::to_string(rel % 4);
            return n;
        }
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "+0x%03" PRIx64, offset);
    return w->label + buf;
}

}  // namespace stereovp
