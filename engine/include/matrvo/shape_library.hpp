#pragma once
// A directory of shape files (such as assets/shapes) addressed by shape name. Scenarios name
// their agents' shapes ("sedan", "bus"); the library finds the file, validates it, builds the
// ShapeModel (CTMAT, disc, ellipse) once per set of CTMAT options and hands out shared immutable
// copies, so that a thousand agents of one shape share one model. Thread-safe.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "matrvo/shape_file.hpp"

namespace matrvo {

class ShapeLibrary {
  public:
    explicit ShapeLibrary(std::filesystem::path directory, CtmatOptions defaults = {});

    const std::filesystem::path& directory() const { return dir_; }
    const CtmatOptions& default_options() const { return defaults_; }

    // Names of every valid shape file in the directory, sorted. Files that fail validation are
    // left out here (get() on them reports the reason).
    std::vector<std::string> names() const;
    bool contains(const std::string& name) const;

    // The file that defines `name`: the *.json file whose "name" field is `name`, else
    // <directory>/<name>.json. Throws InputError (file = the directory) for an unknown name,
    // listing the known ones, or when two files claim the same name.
    std::filesystem::path find(const std::string& name) const;

    // Cached ShapeModel for `name` (library default options, or the given ones).
    std::shared_ptr<const ShapeModel> get(const std::string& name) const;
    std::shared_ptr<const ShapeModel> get(const std::string& name,
                                          const CtmatOptions& options) const;

    // Cached ShapeModel for a shape file anywhere on disk (a scenario may point at its own
    // outline files); keyed by the canonical path.
    std::shared_ptr<const ShapeModel> load(const std::filesystem::path& file) const;
    std::shared_ptr<const ShapeModel> load(const std::filesystem::path& file,
                                           const CtmatOptions& options) const;

    // Drop every cached model and the name index (after files changed on disk).
    void clear();

  private:
    struct IndexEntry {
        std::vector<std::filesystem::path> files;  // more than one: ambiguous
    };
    using Key = std::tuple<std::string, double, double, int>;

    void build_index_locked() const;
    std::filesystem::path find_locked(const std::string& name) const;
    std::shared_ptr<const ShapeModel> load_locked(const std::filesystem::path& file,
                                                  const CtmatOptions& options) const;

    std::filesystem::path dir_;
    CtmatOptions defaults_;
    mutable std::mutex mutex_;
    mutable bool indexed_ = false;
    mutable std::map<std::string, IndexEntry> index_;
    mutable std::map<Key, std::shared_ptr<const ShapeModel>> cache_;
};

}  // namespace matrvo
