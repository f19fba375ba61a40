#include "matrvo/shape_library.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "matrvo/input_error.hpp"

namespace matrvo {
namespace {

// Only the "name" field is needed for the index; a file that does not parse is skipped here and
// reports its own error when it is asked for by file name.
std::string name_in_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) return {};
    return j["name"].get<std::string>();
}

std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(dir, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (it->path().extension() == ".json" && it->is_regular_file(ec))
            files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());  // deterministic, whatever the file system's order
    return files;
}

}  // namespace

ShapeLibrary::ShapeLibrary(std::filesystem::path directory, CtmatOptions defaults)
    : dir_(std::move(directory)), defaults_(defaults) {}

void ShapeLibrary::build_index_locked() const {
    if (indexed_) return;
    index_.clear();
    for (const auto& f : json_files(dir_)) {
        const std::string name = name_in_file(f);
        if (!name.empty()) index_[name].files.push_back(f);
    }
    indexed_ = true;
}

std::vector<std::string> ShapeLibrary::names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    build_index_locked();
    std::vector<std::string> out;
    for (const auto& [name, entry] : index_) {
        if (entry.files.size() != 1) continue;
        try {
            load_shape_file(entry.files.front());
            out.push_back(name);
        } catch (const InputError&) {
        }
    }
    return out;
}

bool ShapeLibrary::contains(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
        find_locked(name);
        return true;
    } catch (const InputError&) {
        return false;
    }
}

std::filesystem::path ShapeLibrary::find(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return find_locked(name);
}

std::filesystem::path ShapeLibrary::find_locked(const std::string& name) const {
    build_index_locked();
    if (const auto it = index_.find(name); it != index_.end()) {
        if (it->second.files.size() == 1) return it->second.files.front();
        throw InputError(dir_.string(), "",
                         "shape \"" + name + "\" is defined by both " +
                             it->second.files[0].filename().string() + " and " +
                             it->second.files[1].filename().string());
    }
    // Fall back on the file name, for files whose "name" field differs from their stem or that
    // do not parse (so that the caller sees the real validation error).
    if (name.find('/') == std::string::npos && name.find('\\') == std::string::npos &&
        name != "." && name != "..") {
        const std::filesystem::path f = dir_ / (name + ".json");
        std::error_code ec;
        if (std::filesystem::is_regular_file(f, ec)) return f;
    }
    std::string known;
    for (const auto& [n, entry] : index_) known += (known.empty() ? "" : ", ") + n;
    throw InputError(
        dir_.string(), "",
        "unknown shape \"" + name + "\" (known: " + (known.empty() ? "none" : known) + ")");
}

std::shared_ptr<const ShapeModel> ShapeLibrary::get(const std::string& name) const {
    return get(name, defaults_);
}

std::shared_ptr<const ShapeModel> ShapeLibrary::get(const std::string& name,
                                                    const CtmatOptions& options) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return load_locked(find_locked(name), options);
}

std::shared_ptr<const ShapeModel> ShapeLibrary::load(const std::filesystem::path& file) const {
    return load(file, defaults_);
}

std::shared_ptr<const ShapeModel> ShapeLibrary::load(const std::filesystem::path& file,
                                                     const CtmatOptions& options) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return load_locked(file, options);
}

std::shared_ptr<const ShapeModel> ShapeLibrary::load_locked(const std::filesystem::path& file,
                                                            const CtmatOptions& options) const {
    std::error_code ec;
    std::filesystem::path canon = std::filesystem::weakly_canonical(file, ec);
    if (ec) canon = file;
    const Key key{canon.string(), options.sample_spacing, options.phi, options.max_tuples};
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    auto model =
        std::make_shared<const ShapeModel>(make_shape_model(load_shape_file(file), options));
    cache_.emplace(key, model);
    return model;
}

void ShapeLibrary::clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    indexed_ = false;
    index_.clear();
    cache_.clear();
}

}  // namespace matrvo
