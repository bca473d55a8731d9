// ToolOptions.h: a small command-line option reader shared by the commands of abinitio::Main.
#pragma once
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace abinitio::tool {

// Splits "--name value" options (and "--flag") from positional arguments; unknown names are errors.
class Options {
public:
    Options(const std::vector<std::string> &args, const std::set<std::string> &withValue,
            const std::set<std::string> &flags = {}) {
        for (size_t i = 0; i < args.size(); i++) {
            const std::string &a = args[i];
            if (a == "--help" || a == "-h") {
                help = true;
            } else if (withValue.count(a)) {
                if (i + 1 >= args.size()) {
                    error = "option " + a + " needs a value";
                    return;
                }
                values[a] = args[++i];
            } else if (flags.count(a)) {
                values[a] = "1";
            } else if (a.size() > 1 && a[0] == '-') {
                error = "unknown option " + a;
                return;
            } else {
                positional.push_back(a);
            }
        }
    }
    bool Has(const std::string &name) const { return values.count(name) > 0; }
    std::string Get(const std::string &name, const std::string &fallback = "") const {
        auto it = values.find(name);
        return it == values.end() ? fallback : it->second;
    }
    bool help = false;
    std::string error;
    std::vector<std::string> positional;

private:
    std::map<std::string, std::string> values;
};

}  // namespace abinitio::tool
