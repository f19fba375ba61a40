#include "cli/sweep_spec.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "geometry/input_file.hpp"
#include "matrvo/corpus.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/limits.hpp"

namespace matrvo::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fnv1a_hex(const std::string& bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

class SpecReader {
  public:
    SpecReader(fs::path file, fs::path shapes)
        : file_(std::move(file)), shapes_(std::move(shapes)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
        throw InputError(file_.string(), field, reason);
    }

    // A non-empty list at `key`.
    const json& list(const json& j, const std::string& key) const {
        const json& v = j.at(key);
        if (!v.is_array()) fail("/" + key, "expected a list");
        if (v.empty()) fail("/" + key, "empty list: a sweep over nothing has no jobs");
        return v;
    }

    void no_duplicates(const json& values, const std::string& field) const {
        for (std::size_t i = 0; i < values.size(); ++i)
            for (std::size_t k = 0; k < i; ++k)
                if (values[i] == values[k])
                    fail(field + "/" + std::to_string(i),
                         "duplicate of item " + std::to_string(k) + " (" + values[i].dump() +
                             "): it would run the same jobs twice");
    }

    std::vector<ScenarioSource> scenarios(const json& list) const {
        std::vector<ScenarioSource> out;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string where = "/scenarios/" + std::to_string(i);
            if (list[i].is_string())
                add_path(list[i].get<std::string>(), where, out);
            else if (list[i].is_object())
                out.push_back(inline_source(list[i], where));
            else
                fail(where, "expected a scenario file, a corpus directory or a scenario object");
        }
        std::set<std::string> labels;
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!labels.insert(out[i].label).second)
                fail(out[i].where, "scenario '" + out[i].label + "' is listed twice");
        return out;
    }

    std::vector<Method> methods(const json& list) const {
        std::vector<Method> out;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string where = "/methods/" + std::to_string(i);
            const auto m = list[i].is_string() ? parse_method(list[i].get<std::string>())
                                               : std::optional<Method>{};
            if (!m)
                fail(where,
                     "unknown method " + list[i].dump() + " (expected " + method_names() + ")");
            out.push_back(*m);
        }
        no_duplicates(list, "/methods");
        return out;
    }

    std::vector<std::uint64_t> seeds(const json& list) const {
        std::vector<std::uint64_t> out;
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (!list[i].is_number_unsigned())
                fail("/seeds/" + std::to_string(i), "expected a non-negative integer");
            out.push_back(list[i].get<std::uint64_t>());
        }
        no_duplicates(list, "/seeds");
        return out;
    }

    // Each value of each key must be accepted by every scenario: tried one at a time, so that an
    // error names the value that is wrong.
    std::vector<std::pair<std::string, std::vector<json>>> params(
        const json& p, const std::vector<ScenarioSource>& sources) const {
        if (!p.is_object()) fail("/params", "expected an object of parameter lists");
        std::vector<std::pair<std::string, std::vector<json>>> out;
        for (const auto& [key, values] : p.items()) {
            const std::string field = "/params/" + key;
            if (!values.is_array()) fail(field, "expected a list of values");
            if (values.empty()) fail(field, "empty list: a sweep over nothing has no jobs");
            no_duplicates(values, field);
            for (std::size_t i = 0; i < values.size(); ++i)
                for (const ScenarioSource& s : sources) check_value(s, key, values[i], i);
            out.emplace_back(key, std::vector<json>(values.begin(), values.end()));
        }
        return out;
    }

  private:
    void add_path(const std::string& text, const std::string& where,
                  std::vector<ScenarioSource>& out) const {
        const fs::path p =
            fs::path(text).is_absolute() ? fs::path(text) : file_.parent_path() / text;
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            if (!fs::exists(p / "corpus.json", ec))
                fail(where, text + " is a directory without corpus.json (not a corpus)");
            for (const CorpusEntry& e : read_corpus_index(p))
                out.push_back(file_source(p / e.file, (fs::path(text) / e.file).string(), where));
            return;
        }
        if (!fs::exists(p, ec)) fail(where, text + ": no such file");
        out.push_back(file_source(p, text, where));
    }

    ScenarioSource file_source(const fs::path& p, const std::string& label,
                               const std::string& where) const {
        ScenarioSource s;
        s.label = label;
        s.file = p;
        s.where = where;
        const std::string text = read_input_file(p);
        s.own_seed = load_scenario(p, shapes_).scenario.seed;  // every error names the file
        s.document = json::parse(text);
        s.file_hash = fnv1a_hex(text);
        return s;
    }

    ScenarioSource inline_source(const json& j, const std::string& where) const {
        if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty())
            fail(where + "/name", "an inline scenario needs a name (its label in results.csv)");
        ScenarioSource s;
        s.label = j["name"].get<std::string>();
        s.file = file_;
        s.where = where;
        s.document = j;
        s.own_seed =
            prepare_scenario(parse_scenario(j.dump(), file_.string() + ":" + where), file_, shapes_)
                .scenario.seed;
        return s;
    }

    void check_value(const ScenarioSource& s, const std::string& key, const json& value,
                     std::size_t i) const {
        json doc = s.document;
        doc["params"][key] = value;
        const std::string field = "/params/" + key;
        try {
            parse_scenario(doc.dump(), s.label);
        } catch (const InputError& e) {
            if (e.field() == field && e.reason().find("unknown") != std::string::npos)
                fail(field, "not a scenario parameter (" + e.reason() +
                                "; the keys of a scenario's \"params\": docs/scenarios.md)");
            fail(field + "/" + std::to_string(i),
                 e.reason() + " (" + e.field() + " of " + s.label + ")");
        }
    }

    fs::path file_, shapes_;
};

}  // namespace

SweepAxes SweepSpec::axes() const {
    SweepAxes a;
    a.scenarios = scenarios.size();
    a.seeds = seeds.empty() ? 1 : seeds.size();
    for (const auto& p : params) a.params.push_back(p.second.size());
    a.methods = methods.size();
    return a;
}

SweepSpec read_sweep_spec(const fs::path& file, const fs::path& shapes) {
    SweepSpec spec;
    spec.file = file;
    const SpecReader r(file, shapes);
    json j;
    try {
        j = json::parse(read_input_file(file));
    } catch (const json::parse_error& e) {
        r.fail("", std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) r.fail("", "expected a JSON object");
    for (const auto& [key, value] : j.items())
        if (key != "scenarios" && key != "methods" && key != "seeds" && key != "params" &&
            key != "steps" && key != "audit")
            r.fail("/" + key,
                   "unknown key (expected scenarios, methods, seeds, params, steps, audit)");
    for (const char* required : {"scenarios", "methods"})
        if (!j.contains(required)) r.fail(std::string("/") + required, "missing");
    spec.canonical = j;
    spec.methods = r.methods(r.list(j, "methods"));
    if (j.contains("seeds")) spec.seeds = r.seeds(r.list(j, "seeds"));
    if (j.contains("steps")) {
        const json& s = j["steps"];
        if (!s.is_number_integer() || s.get<long long>() < 1 ||
            s.get<long long>() > limits::kMaxSteps)
            r.fail("/steps", "expected an integer in 1.." + std::to_string(limits::kMaxSteps));
        spec.steps = s.get<int>();
    }
    if (j.contains("audit")) {
        if (!j["audit"].is_boolean()) r.fail("/audit", "expected true or false");
        spec.audit = j["audit"].get<bool>();
    }
    spec.scenarios = r.scenarios(r.list(j, "scenarios"));
    if (j.contains("params")) spec.params = r.params(j["params"], spec.scenarios);
    if (job_count(spec.axes()) > kMaxSweepJobs)
        r.fail("", "more than " + std::to_string(kMaxSweepJobs) + " jobs");
    return spec;
}

Scenario job_scenario(const SweepSpec& spec, const JobCoords& c) {
    const ScenarioSource& s = spec.scenarios[c.scenario];
    json doc = s.document;
    if (!spec.seeds.empty()) doc["seed"] = spec.seeds[c.seed];
    for (std::size_t k = 0; k < spec.params.size(); ++k)
        doc["params"][spec.params[k].first] = spec.params[k].second[c.params[k]];
    return parse_scenario(doc.dump(), s.file.string());
}

json job_combination(const SweepSpec& spec, const JobCoords& c) {
    const ScenarioSource& s = spec.scenarios[c.scenario];
    json params = json::object();
    for (std::size_t k = 0; k < spec.params.size(); ++k)
        params[spec.params[k].first] = spec.params[k].second[c.params[k]];
    return {{"scenario", s.label},
            {"method", std::string(method_name(spec.methods[c.method]))},
            {"seed", spec.seeds.empty() ? s.own_seed : spec.seeds[c.seed]},
            {"params", params}};
}

json sweep_identity(const SweepSpec& spec) {
    json files = json::object();
    for (const ScenarioSource& s : spec.scenarios)
        if (!s.file_hash.empty()) files[s.label] = s.file_hash;
    return {{"spec", spec.canonical}, {"scenario_files", files}};
}

}  // namespace matrvo::cli
