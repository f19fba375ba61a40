#include "matrvo/corpus.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"
#include "matrvo/scenario.hpp"
#include "matrvo/shape_file.hpp"
#include "scenario/split_mix.hpp"
#include "shape/proxies.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

// Ring spacings (neighbouring bodies' disc-centre distance / the widest disc diameter): sparse,
// medium and the densest the corpus asks for.
constexpr double kSpacings[] = {2.6, 1.8, 1.3};
constexpr HeadingPolicy kPolicies[] = {HeadingPolicy::fixed, HeadingPolicy::velocity,
                                       HeadingPolicy::fit};
// Scenes are widened by this factor until they load (outlines overlapping at the start).
constexpr double kWiden = 1.08;
constexpr int kMaxWiden = 25;

struct CShape {
    std::string name;
    Polygon outline;
    double mass = 0.0;
    Circle disc;  // minimum enclosing disc, local frame
    double reach() const { return reach_from_origin(disc); }
    double diameter() const { return 2.0 * disc.r; }
};

Polygon shifted(const Polygon& p, const Vec2& d) {
    Polygon q = p;
    for (Vec2& v : q) v += d;
    return q;
}

Polygon rectangle(double x0, double y0, double x1, double y1) {
    return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

// 18 m articulated bus: two sections and a narrower bellows, centred.
Polygon articulated_bus() {
    return {Vec2(-9.0, -1.275), Vec2(-0.4, -1.275), Vec2(-0.4, -1.15), Vec2(0.4, -1.15),
            Vec2(0.4, -1.275),  Vec2(9.0, -1.275),  Vec2(9.0, 1.275),  Vec2(0.4, 1.275),
            Vec2(0.4, 1.15),    Vec2(-0.4, 1.15),   Vec2(-0.4, 1.275), Vec2(-9.0, 1.275)};
}

// 55 m hull, 9 m beam, origin at the middle of its flat stern, bow along +x.
Polygon hull_from_stern() {
    return {Vec2(0, -4.5), Vec2(38, -4.5), Vec2(48, -3), Vec2(55, 0),
            Vec2(48, 3),   Vec2(38, 4.5),  Vec2(0, 4.5)};
}

// A crescent robot (1.2 m across, open toward +x): the outer circle (radius 0.6 about the
// origin) minus a circle of radius 0.45 about (0.3, 0), its horns cut flat at x = 0.3.
Polygon crescent() {
    Polygon p;
    for (int k = 0; k <= 16; ++k) {  // outer arc, 60 -> 300 degrees
        const double a = (60.0 + 240.0 * k / 16.0) * kPi / 180.0;
        p.emplace_back(0.6 * std::cos(a), 0.6 * std::sin(a));
    }
    for (int k = 0; k <= 12; ++k) {  // inner arc, 270 -> 90 degrees (clockwise)
        const double a = (270.0 - 180.0 * k / 12.0) * kPi / 180.0;
        p.emplace_back(0.3 + 0.45 * std::cos(a), 0.45 * std::sin(a));
    }
    return p;
}

std::string shape_json(const CShape& s, const std::string& description) {
    nlohmann::json v = nlohmann::json::array();
    for (const Vec2& p : s.outline) v.push_back({p.x(), p.y()});
    return nlohmann::json{
               {"name", s.name}, {"description", description}, {"mass", s.mass}, {"vertices", v}}
               .dump(2) +
           "\n";
}

class Builder {
  public:
    Builder(fs::path dir, const CorpusOptions& o) : dir_(std::move(dir)), opt_(o), rng_{o.seed} {
        fs::create_directories(dir_ / "shapes");
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(o.shipped_shapes))
            if (e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            const ShapeDef d = load_shape_file(f);
            std::ifstream in(f, std::ios::binary);
            std::stringstream ss;
            ss << in.rdbuf();
            write_file_atomically(dir_ / "shapes" / (d.name + ".json"), ss.str());
            add(CShape{d.name, d.vertices, d.mass, {}});
            shipped_.push_back(d.name);
        }
        // Outlines given from a corner / the rear / the front, the same bodies centred.
        derive("rect_corner", rectangle(0, 0, 4.5, 1.8), 1450,
               "4.5 x 1.8 m rectangle given from its corner (origin at the rear right corner)");
        derive("rect_centred", rectangle(-2.25, -0.9, 2.25, 0.9), 1450,
               "4.5 x 1.8 m rectangle centred on its origin");
        derive("van_rear", shifted(shape("van").outline, Vec2(2.65, 0)), shape("van").mass,
               "the van with its origin at the middle of its rear bumper");
        derive("truck_front", shifted(shape("truck_trailer").outline, Vec2(-8.25, 0)),
               shape("truck_trailer").mass,
               "the truck and trailer with its origin at the middle of its front bumper");
        derive("artic_bus", articulated_bus(), 28000, "18 m articulated bus, centred");
        derive("hull_stern", hull_from_stern(), 800000,
               "55 x 9 m hull with its origin at its stern, bow along +x");
        derive("crescent_robot", crescent(), 40,
               "crescent-shaped robot, 1.2 m across, open toward +x");
    }

    std::vector<CorpusEntry> run() {
        const int n = opt_.count;
        const int width = n > 99 ? 3 : 2;
        for (int i = 0; i < n; ++i) {
            const int recipe = i % 50;
            std::ostringstream nm;
            nm << "c";
            nm.width(width);
            nm.fill('0');
            nm << i;
            index_ = i;
            policy_ = kPolicies[static_cast<std::size_t>(
                (static_cast<std::uint64_t>(i) + opt_.seed) % 3)];
            build(recipe, nm.str());
        }
        nlohmann::json scenes = nlohmann::json::array();
        for (const CorpusEntry& e : entries_)
            scenes.push_back({{"file", e.file},
                              {"family", e.family},
                              {"heading_policy", e.heading_policy},
                              {"agents", e.agents},
                              {"spacing", e.spacing}});
        write_file_atomically(
            dir_ / "corpus.json",
            nlohmann::json{{"seed", opt_.seed}, {"count", n}, {"scenes", scenes}}.dump(2) + "\n");
        return entries_;
    }

  private:
    const CShape& shape(const std::string& name) const { return shapes_.at(name); }

    void add(CShape s) {
        s.disc = min_enclosing_disc(s.outline);
        shapes_[s.name] = std::move(s);
    }
    void derive(const std::string& name, Polygon outline, double mass, const std::string& what) {
        add(CShape{name, std::move(outline), mass, {}});
        write_file_atomically(dir_ / "shapes" / (name + ".json"), shape_json(shape(name), what));
    }
    // A shipped outline moved in its local frame so that its origin lies near or beyond the edge
    // of its bounding box (the offset is drawn from the seed).
    std::string offset_shape(const std::string& base) {
        const CShape& b = shape(base);
        Vec2 lo = b.outline[0], hi = b.outline[0];
        for (const Vec2& v : b.outline) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        const Vec2 half = 0.5 * (hi - lo);
        const double sx = rng_.uniform01() < 0.5 ? -1.0 : 1.0;
        const Vec2 d(sx * rng_.uniform(0.8, 1.5) * half.x(), rng_.uniform(-1.5, 1.5) * half.y());
        const std::string name = base + "_off" + std::to_string(index_);
        std::ostringstream what;
        what << "the " << base << " outline moved by (" << d.x() << ", " << d.y()
             << ") m in its local frame";
        derive(name, shifted(b.outline, d), b.mass, what.str());
        return name;
    }

    std::string pick(const std::vector<std::string>& pool) {
        return pool[static_cast<std::size_t>(rng_.below(static_cast<int>(pool.size())))];
    }
    std::vector<std::string> pick_some(std::vector<std::string> pool, int k) {
        std::vector<std::string> out;
        for (int i = 0; i < k && !pool.empty(); ++i) {
            const auto j = static_cast<std::size_t>(rng_.below(static_cast<int>(pool.size())));
            out.push_back(pool[j]);
            pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(j));
        }
        return out;
    }
    std::vector<std::string> group_pool() const {  // every outline but the truck and the hull
        std::vector<std::string> p;
        for (const std::string& s : shipped_)
            if (s != "truck_trailer") p.push_back(s);
        p.push_back("rect_corner");
        p.push_back("crescent_robot");
        p.push_back("van_rear");
        return p;
    }

    Scenario base(const std::string& name, const std::vector<std::string>& shapes) {
        Scenario s;
        s.name = name;
        s.shapes_dir = "shapes";
        s.seed = rng_.next() % 1000000;
        const double vmax = rng_.uniform(1.5, 3.0);
        s.agent_defaults.max_speed = vmax;
        s.agent_defaults.pref_speed = 0.8 * vmax;
        s.agent_defaults.heading_policy = policy_;
        double smallest = 1e9;
        for (const std::string& n : shapes) smallest = std::min(smallest, shape(n).diameter());
        s.agent_defaults.goal_radius = smallest < 1.5 ? 0.5 : 1.0;
        return s;
    }

    double widest(const std::vector<std::string>& shapes) const {
        double d = 0.0;
        for (const std::string& n : shapes) d = std::max(d, shape(n).diameter());
        return d;
    }

    // A ring of `count` agents (shapes cyclic) whose neighbouring disc centres are `spacing`
    // widest-diameters apart, or more where outlines with distant origins need it.
    Generator ring(const std::vector<std::string>& shapes, int count, double spacing) const {
        Generator g;
        g.kind = GeneratorKind::ring;
        g.shapes = shapes;
        g.count = count;
        const double rc = spacing * widest(shapes) / (2.0 * std::sin(kPi / count));
        double r = 0.0;
        for (const std::string& n : shapes) {  // the body faces the centre: its disc centre is
            const Vec2 c = shape(n).disc.c;    // c.x further in and c.y sideways
            r = std::max(r, c.x() + std::sqrt(std::max(rc * rc - c.y() * c.y(), 0.0)));
        }
        g.radius = r;
        return g;
    }

    // Smallest neighbour distance of the bounding-disc centres on the ring / widest diameter.
    double ring_spacing(const Generator& g) const {
        std::vector<Vec2> c;
        for (int k = 0; k < g.count; ++k) {
            const double a = 2.0 * kPi * k / g.count;
            const Vec2 u(std::cos(a), std::sin(a));
            const Vec2 lc = shape(g.shapes[static_cast<std::size_t>(k) % g.shapes.size()]).disc.c;
            c.push_back(g.center + g.radius * u - lc.x() * u - lc.y() * perp(u));
        }
        double m = 1e300;
        for (int k = 0; k < g.count; ++k)
            m = std::min(
                m, (c[static_cast<std::size_t>(k)] - c[static_cast<std::size_t>((k + 1) % g.count)])
                       .norm());
        return m / widest(g.shapes);
    }

    Generator box(const std::vector<std::string>& shapes, int count, const Vec2& min, double side,
                  const Vec2& goal_min) const {
        Generator g;
        g.kind = GeneratorKind::box;
        g.shapes = shapes;
        g.count = count;
        g.min = min;
        g.max = min + Vec2(side, side);
        g.goal_min = goal_min;
        return g;
    }
    double box_side(const std::vector<std::string>& shapes, int count) const {
        const double r = max_reach(shapes);
        return std::max(2.0 * r + 0.5,
                        std::sqrt(static_cast<double>(count)) * (2.0 * r + 0.1) * 1.7);
    }
    double max_reach(const std::vector<std::string>& shapes) const {
        double r = 0.0;
        for (const std::string& n : shapes) r = std::max(r, shape(n).reach());
        return r;
    }

    // The scene at widening `scale`; the first that loads is written.
    using Make = std::function<Scenario(double scale)>;

    void emit(const std::string& stem, const std::string& family, const Make& make,
              bool mixed_speeds = false) {
        const std::string file = stem + "_" + family + ".json";
        const fs::path path = dir_ / file;
        double scale = 1.0;
        for (int attempt = 0;; ++attempt, scale *= kWiden) {
            Scenario s = make(scale);
            s.name = stem + "_" + family;
            try {
                LoadedScenario l = prepare_scenario(s, path);
                const bool is_ring =
                    !s.generators.empty() && s.generators[0].kind == GeneratorKind::ring;
                const double spacing = is_ring ? ring_spacing(s.generators[0]) : 0.0;
                if (mixed_speeds) s = with_mixed_speeds(s, l);
                finish(s, l);
                write_file_atomically(path, scenario_to_json(s), ".tmp-save");
                CorpusEntry e;
                e.file = file;
                e.family = family;
                e.heading_policy =
                    std::string(heading_policy_name(s.agent_defaults.heading_policy));
                e.agents = l.agents.size();
                e.spacing = spacing;
                entries_.push_back(e);
                return;
            } catch (const InputError&) {
                if (attempt + 1 >= kMaxWiden) throw;
            }
        }
    }

    // Every agent explicit, its top speed cycling through four values around the scene's.
    Scenario with_mixed_speeds(Scenario s, const LoadedScenario& l) {
        s.generators.clear();
        s.agents = l.agents;
        const double factors[] = {0.4, 0.7, 1.0, 1.4};
        const int shift = rng_.below(4);
        for (std::size_t k = 0; k < s.agents.size(); ++k) {
            AgentParams& p = s.agents[k].params;
            p.max_speed =
                s.agent_defaults.max_speed * factors[(k + static_cast<std::size_t>(shift)) % 4];
            p.pref_speed = 0.8 * p.max_speed;
        }
        return s;
    }

    // Duration: two and a half free-flow times of the slowest straight trip plus 30 s, in whole
    // 10 s, between 60 and 600 s (the largest rings need about 420 s: a cap of 300 s gave them
    // less than two free-flow times).
    static void finish(Scenario& s, const LoadedScenario& l) {
        double ff = 0.0;
        for (const ScenarioAgent& a : l.agents)
            if (a.goal) ff = std::max(ff, (*a.goal - a.position).norm() / a.params.pref_speed);
        for (const ScenarioAgent& a : s.agents)
            if (a.goal) ff = std::max(ff, (*a.goal - a.position).norm() / a.params.pref_speed);
        s.duration = std::clamp(10.0 * std::ceil((2.5 * ff + 30.0) / 10.0), 60.0, 600.0);
    }

    void build(int recipe, const std::string& stem) {
        const double spacing = kSpacings[static_cast<std::size_t>(rng_.below(3))];
        if (recipe < 13) {  // one shipped shape per ring, density varying with the index
            const std::string sh = shipped_[static_cast<std::size_t>(recipe) % shipped_.size()];
            const double sp = kSpacings[static_cast<std::size_t>((recipe + opt_.seed) % 3)];
            const int count = 8 + rng_.below(13);
            Scenario s0 = base("", {sh});
            emit(stem, "ring", [&](double scale) {
                Scenario s = s0;
                s.generators = {ring({sh}, count, sp * scale)};
                return s;
            });
        } else if (recipe < 21) {  // mixtures of 3 to 5 shipped shapes
            const auto shapes = pick_some(shipped_, 3 + rng_.below(3));
            const double sp = kSpacings[static_cast<std::size_t>(recipe % 3)];
            const int count = 12 + rng_.below(13);
            Scenario s0 = base("", shapes);
            emit(stem, "ring_mix", [&](double scale) {
                Scenario s = s0;
                s.generators = {ring(shapes, count, sp * scale)};
                return s;
            });
        } else if (recipe < 27) {  // outlines whose origin is far from their centre
            std::vector<std::string> shapes;
            switch (recipe - 21) {
                case 0:
                    shapes = {"rect_corner"};
                    break;
                case 1:
                    shapes = {"van_rear"};
                    break;
                case 2:
                    shapes = {"truck_front", "sedan"};
                    break;
                case 3:
                    shapes = {"crescent_robot", "rect_corner", "car_open_doors"};
                    break;
                default:
                    shapes = {offset_shape(pick(shipped_)), pick(shipped_)};
                    break;
            }
            const int count = 8 + rng_.below(13);
            Scenario s0 = base("", shapes);
            emit(stem, "ring_offset", [&](double scale) {
                Scenario s = s0;
                s.generators = {ring(shapes, count, spacing * scale)};
                return s;
            });
        } else if (recipe < 31) {  // very long bodies
            std::vector<std::string> shapes;
            switch (recipe - 27) {
                case 0:
                    shapes = {"truck_trailer"};
                    break;
                case 1:
                    shapes = {"artic_bus"};
                    break;
                case 2:
                    shapes = {"truck_trailer", "artic_bus", "bus"};
                    break;
                default:
                    shapes = {"hull_stern", "sedan", "van", "car_open_doors"};
                    break;
            }
            const int count = recipe == 30 ? 8 : 6 + rng_.below(9);
            Scenario s0 = base("", shapes);
            emit(stem, "ring_long", [&](double scale) {
                Scenario s = s0;
                s.generators = {ring(shapes, count, spacing * scale)};
                return s;
            });
        } else if (recipe < 35) {  // mixed top speeds in one scene
            if (recipe < 33) {
                const auto shapes = pick_some(shipped_, 2 + rng_.below(3));
                const int count = 12 + rng_.below(9);
                Scenario s0 = base("", shapes);
                emit(
                    stem, "mixed_speeds",
                    [&](double scale) {
                        Scenario s = s0;
                        s.generators = {ring(shapes, count, spacing * scale)};
                        return s;
                    },
                    true);
            } else {
                groups(stem, "mixed_speeds", recipe == 33 ? 2 : 4, true);
            }
        } else if (recipe < 40) {
            groups(stem, "swap2", 2, false);
        } else if (recipe < 45) {
            groups(stem, "swap4", 4, false);
        } else {
            pillars(stem, recipe % 2 == 0 ? 2 : 4);
        }
    }

    // Two groups swapping sides along x, or four (from the four sides to the opposite ones).
    void groups(const std::string& stem, const std::string& family, int n, bool mixed) {
        const auto shapes = pick_some(group_pool(), 1 + rng_.below(3));
        const int per = n == 2 ? 4 + rng_.below(7) : 3 + rng_.below(5);
        const double gap_factor = rng_.uniform(0.5, 1.5);
        Scenario s0 = base("", shapes);
        emit(
            stem, family,
            [&](double scale) {
                Scenario s = s0;
                const double side = box_side(shapes, per) * scale;
                const double gap = side * gap_factor + 2.0 * max_reach(shapes);
                const double h = 0.5 * gap;
                // Box k starts on side k and ends on the opposite side.
                const Vec2 mins[] = {Vec2(-h - side, -0.5 * side), Vec2(h, -0.5 * side),
                                     Vec2(-0.5 * side, -h - side), Vec2(-0.5 * side, h)};
                for (int k = 0; k < n; ++k) {
                    const int opp = k ^ 1;
                    s.generators.push_back(box(shapes, per, mins[k], side, mins[opp]));
                }
                return s;
            },
            mixed);
    }

    // A grid of square pillars between groups that cross it (two perpendicular, or four).
    void pillars(const std::string& stem, int n) {
        const auto shapes = pick_some(group_pool(), 1 + rng_.below(3));
        const int per = 3 + rng_.below(5);
        const int m = 3 + rng_.below(3);
        const double size = rng_.uniform(0.6, 1.5);
        const double gap_factor = rng_.uniform(1.8, 3.0);
        Scenario s0 = base("", shapes);
        emit(stem, "pillars", [&](double scale) {
            Scenario s = s0;
            const double pitch = size + gap_factor * widest(shapes) * scale;
            const double field = 0.5 * (m - 1) * pitch + 0.5 * size;
            for (int i = 0; i < m; ++i)
                for (int j = 0; j < m; ++j) {
                    const Vec2 c(-0.5 * (m - 1) * pitch + i * pitch,
                                 -0.5 * (m - 1) * pitch + j * pitch);
                    s.obstacles.push_back(
                        Obstacle{rectangle(c.x() - 0.5 * size, c.y() - 0.5 * size,
                                           c.x() + 0.5 * size, c.y() + 0.5 * size)});
                }
            const double side = box_side(shapes, per) * scale;
            const double h = field + max_reach(shapes) + 1.0;
            const Vec2 mins[] = {Vec2(-h - side, -0.5 * side), Vec2(h, -0.5 * side),
                                 Vec2(-0.5 * side, -h - side), Vec2(-0.5 * side, h)};
            if (n == 2) {  // west -> east and south -> north: the streams cross in the field
                s.generators.push_back(box(shapes, per, mins[0], side, mins[1]));
                s.generators.push_back(box(shapes, per, mins[2], side, mins[3]));
            } else {
                for (int k = 0; k < 4; ++k)
                    s.generators.push_back(box(shapes, per, mins[k], side, mins[k ^ 1]));
            }
            return s;
        });
    }

    fs::path dir_;
    CorpusOptions opt_;
    SplitMix64 rng_;
    std::map<std::string, CShape> shapes_;
    std::vector<std::string> shipped_;
    std::vector<CorpusEntry> entries_;
    int index_ = 0;
    HeadingPolicy policy_ = HeadingPolicy::fixed;
};

}  // namespace

std::vector<std::string> corpus_families() {
    return {"ring",         "ring_mix", "ring_offset", "ring_long",
            "mixed_speeds", "swap2",    "swap4",       "pillars"};
}

std::vector<CorpusEntry> write_corpus(const std::filesystem::path& dir,
                                      const CorpusOptions& options) {
    if (options.count < 1) throw InputError("", "--count", "must be >= 1");
    std::error_code ec;
    // Checked before anything is created: the scenes are built from the shipped shapes.
    if (!fs::is_directory(options.shipped_shapes, ec))
        throw InputError(options.shipped_shapes.string(), "",
                         "not a directory: the shipped shape library the corpus is built from "
                         "($MATRVO_ASSETS_DIR/shapes when that is set; nothing was written)");
    // A corpus goes into a new or empty directory: writing over an older one would replace its
    // scenes and leave those beyond the new count behind, under an index that no longer lists
    // them.
    if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec))
        throw InputError(dir.string(), "",
                         "directory is not empty; write a corpus into a new or empty directory "
                         "(nothing was changed)");
    fs::create_directories(dir / "shapes", ec);
    if (ec) throw InputError(dir.string(), "", "cannot create directory: " + ec.message());
    return Builder(dir, options).run();
}

std::vector<CorpusEntry> read_corpus_index(const std::filesystem::path& dir) {
    const fs::path f = dir / "corpus.json";
    std::ifstream in(f, std::ios::binary);
    if (!in) throw InputError(f.string(), "", "cannot open file (not a corpus directory?)");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(f.string(), "", std::string("malformed JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("scenes") || !j["scenes"].is_array())
        throw InputError(f.string(), "/scenes", "expected an array of scenes");
    std::vector<CorpusEntry> out;
    for (std::size_t i = 0; i < j["scenes"].size(); ++i) {
        const auto& s = j["scenes"][i];
        const std::string where = "/scenes/" + std::to_string(i);
        if (!s.is_object() || !s.contains("file") || !s["file"].is_string())
            throw InputError(f.string(), where + "/file", "expected a file name");
        CorpusEntry e;
        e.file = s["file"].get<std::string>();
        e.family = s.value("family", "");
        e.heading_policy = s.value("heading_policy", "");
        e.agents = s.value("agents", std::size_t{0});
        e.spacing = s.value("spacing", 0.0);
        out.push_back(e);
    }
    return out;
}

}  // namespace matrvo
