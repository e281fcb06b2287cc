#include "models/rtl/rtl_model_registry.h"

namespace stereovp {

namespace {

std::vector<RtlModelInfo>& models() {
    static std::vector<RtlModelInfo> all;
    return all;
}

}  // namespace

const std::vector<RtlModelInfo>& rtl_models() { return models(); }

const RtlModelInfo* find_rtl_model(const std::string& type, const std::map<std::string, long long>& params) {
    for (const RtlModelInfo& m : models())
        if (m.type == type && m.params == params) return &m;
    return nullptr;
}

RtlModelRegistration::RtlModelRegistration(RtlModelInfo info) { models().push_back(std::move(info)); }

}  // namespace stereovp
