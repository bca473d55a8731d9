#include "abinitio/Demo.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace abinitio {

bool DemoInfo::HasVariant(const std::string &name) const {
    if (name.empty()) return true;
    for (const Variant &v : variants)
        if (v.name == name) return true;
    return false;
}

bool Demo::VariantIs(const std::string &name) const {
    if (info && !info->HasVariant(name)) {
        std::fprintf(stderr, "abinitio: demo '%s' asks for variant '%s', which it does not register\n",
                     info->id.c_str(), name.c_str());
        std::abort();
    }
    return variant == name;
}

static std::vector<DemoInfo> &Table() {
    static std::vector<DemoInfo> table;
    return table;
}

// Section numbers compare numerically part by part, so "2.10" follows "2.9".
static bool SectionLess(const std::string &a, const std::string &b) {
    std::istringstream sa(a), sb(b);
    std::string pa, pb;
    while (true) {
        bool ga = bool(std::getline(sa, pa, '.')), gb = bool(std::getline(sb, pb, '.'));
        if (!ga || !gb) return !ga && gb;
        int na = std::atoi(pa.c_str()), nb = std::atoi(pb.c_str());
        if (na != nb) return na < nb;
    }
}

DemoRegistrar::DemoRegistrar(DemoInfo info) {
    auto &table = Table();
    for (const DemoInfo &d : table)
        if (d.id == info.id)
            std::fprintf(stderr, "abinitio: demo id '%s' registered twice\n", info.id.c_str());
    table.push_back(std::move(info));
    std::stable_sort(table.begin(), table.end(), [](const DemoInfo &a, const DemoInfo &b) {
        if (a.chapter != b.chapter) return a.chapter < b.chapter;
        if (a.section != b.section) return SectionLess(a.section, b.section);
        return a.id < b.id;
    });
}

const std::vector<DemoInfo> &Demos() { return Table(); }

const DemoInfo *FindDemo(const std::string &id) {
    for (const DemoInfo &d : Table())
        if (d.id == id) return &d;
    return nullptr;
}

}  // namespace abinitio
