#include "geometry/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <system_error>
#include <vector>

#include "matrvo/input_error.hpp"

namespace matrvo {
namespace {

namespace fs = std::filesystem;

std::string reason(const std::string& what, int error) {
    return what + ": " + std::strerror(error);
}

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// The path whose inode is replaced: `file` itself, or for a symbolic link the file it points to.
// Sets `exists` and, if it exists, `st`. Throws when the target may not or cannot be replaced.
fs::path resolve_target(const fs::path& file, const std::string& field, bool& exists,
                        struct stat& st) {
    exists = false;
    if (file.empty()) throw InputError("", field, "empty output path");
    if (::lstat(file.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ENOENT) return file;
        throw InputError(file.string(), field, reason("cannot write", e));
    }
    fs::path target = file;
    if (S_ISLNK(st.st_mode)) {
        std::error_code ec;
        target = fs::canonical(file, ec);
        if (ec)
            throw InputError(file.string(), field,
                             "is a symbolic link to a missing file (" + ec.message() +
                                 "); refusing to replace it");
        if (::stat(target.c_str(), &st) != 0) {
            const int e = errno;
            throw InputError(file.string(), field, reason("cannot write", e));
        }
    }
    if (!S_ISREG(st.st_mode))
        throw InputError(file.string(), field,
                         std::string("is ") + kind_of(st.st_mode) +
                             ", not a regular file; refusing to replace it");
    exists = true;
    return target;
}

// The process's umask without changing it (umask(2) can only be read by setting it).
mode_t current_umask() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "Umask:") {
            unsigned value = 0;
            if (status >> std::oct >> value) return static_cast<mode_t>(value);
            break;
        }
    }
    return 022;
}

// "<dir>/<name>.tmp-XXXXXX", the name shortened so that the temporary's name stays within
// NAME_MAX.
std::string temporary_template(const fs::path& target) {
    constexpr std::size_t kSuffix = 11;  // ".tmp-XXXXXX"
    std::string name = target.filename().string();
    if (name.size() + kSuffix > 255) name.resize(255 - kSuffix);
    const fs::path dir = target.parent_path();
    return (dir.empty() ? fs::path(name) : dir / name).string() + ".tmp-XXXXXX";
}

// ---- removal of open temporaries on SIGINT / SIGTERM / SIGHUP ------------------------------
// The handler may only call async-signal-safe functions: it walks a fixed table of path buffers
// (lock-free flags, no allocation), unlink(2)s every one in use, restores the default action and
// raises the signal again, so that the process ends with the status the signal gives. The handler
// is installed while at least one temporary is open, and only for signals whose action is the
// default (a program that handles SIGINT itself keeps its handler).

constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

struct Slot {
    std::atomic<bool> used{false};
    char path[kPathBytes];
};
static_assert(std::atomic<bool>::is_always_lock_free);

Slot g_slots[kSlots];
std::mutex g_mutex;  // registration only; never taken by the handler
int g_open = 0;
struct sigaction g_previous[std::size(kSignals)];
bool g_installed[std::size(kSignals)] = {};

extern "C" void remove_temporaries_and_reraise(int sig) {
    for (Slot& s : g_slots)
        if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);
    struct sigaction dfl = {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    ::raise(sig);  // blocked until the handler returns, then the default action
}

void install_handlers() {
    for (std::size_t k = 0; k < std::size(kSignals); ++k) {
        struct sigaction now = {};
        ::sigaction(kSignals[k], nullptr, &now);
        g_installed[k] = !(now.sa_flags & SA_SIGINFO) && now.sa_handler == SIG_DFL;
        if (!g_installed[k]) continue;
        struct sigaction act = {};
        act.sa_handler = remove_temporaries_and_reraise;
        sigemptyset(&act.sa_mask);
        for (const int s : kSignals) sigaddset(&act.sa_mask, s);
        ::sigaction(kSignals[k], &act, &g_previous[k]);
    }
}

void restore_handlers() {
    for (std::size_t k = 0; k < std::size(kSignals); ++k)
        if (g_installed[k]) ::sigaction(kSignals[k], &g_previous[k], nullptr);
}

// The slot holding `path`, or -1 when the table is full or the path too long (the file is then
// written all the same, only without removal on a signal).
int register_temporary(const std::string& path) {
    std::lock_guard lock(g_mutex);
    if (path.size() >= kPathBytes) return -1;
    for (int i = 0; i < kSlots; ++i) {
        Slot& s = g_slots[i];
        if (s.used.load(std::memory_order_relaxed)) continue;
        std::memcpy(s.path, path.c_str(), path.size() + 1);
        if (g_open++ == 0) install_handlers();
        s.used.store(true, std::memory_order_release);
        return i;
    }
    return -1;
}

void unregister_temporary(int slot) {
    if (slot < 0) return;
    std::lock_guard lock(g_mutex);
    g_slots[slot].used.store(false, std::memory_order_release);
    if (--g_open == 0) restore_handlers();
}

}  // namespace

void check_output_path(const fs::path& file, std::string_view field) {
    bool exists = false;
    struct stat st = {};
    resolve_target(file, std::string(field), exists, st);
}

bool same_file(const fs::path& a, const fs::path& b) {
    struct stat sa = {};
    struct stat sb = {};
    if (a.empty() || b.empty() || ::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0)
        return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_overwriting(const fs::path& output, const fs::path& input, std::string_view field) {
    if (same_file(output, input))
        throw InputError(
            output.string(), std::string(field),
            "is the same file as the input " + input.string() + "; refusing to overwrite it");
}

AtomicFile::AtomicFile(const fs::path& file, std::string field)
    : file_(file), field_(std::move(field)) {
    bool exists = false;
    struct stat st = {};
    target_ = resolve_target(file, field_, exists, st);
    std::string name = temporary_template(target_);
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back('\0');
    fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
    if (fd_ < 0) {
        const int e = errno;
        throw InputError(file_.string(), field_,
                         reason("cannot create a file in its directory", e));
    }
    temporary_ = buf.data();
    slot_ = register_temporary(temporary_.string());
    const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
    if (::fchmod(fd_, mode) != 0) fail("cannot set the permissions", errno);
    buffer_.reserve(64 * 1024);
}

AtomicFile::~AtomicFile() {
    abandon();
}

void AtomicFile::abandon() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    temporary_.clear();
    unregister_temporary(slot_);
    slot_ = -1;
}

void AtomicFile::fail(const std::string& what, int error) {
    abandon();
    throw InputError(file_.string(), field_, reason(what, error));
}

void AtomicFile::write_all(const char* p, std::size_t left) {
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0) {
            const int e = errno;
            if (e == EINTR) continue;
            fail("cannot write", e);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

void AtomicFile::write(std::string_view bytes) {
    if (fd_ < 0) throw InputError(file_.string(), field_, "write after the file was closed");
    if (buffer_.size() + bytes.size() > buffer_.capacity()) {
        write_all(buffer_.data(), buffer_.size());
        buffer_.clear();
    }
    if (bytes.size() >= buffer_.capacity())
        write_all(bytes.data(), bytes.size());  // a large block goes straight to the file
    else
        buffer_.append(bytes);
}

void AtomicFile::commit() {
    if (fd_ < 0) throw InputError(file_.string(), field_, "commit after the file was closed");
    write_all(buffer_.data(), buffer_.size());
    buffer_.clear();
    if (::fsync(fd_) != 0) fail("cannot write (fsync)", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot write (close)", errno);
    // The target may have changed since the constructor looked at it; look again just before.
    try {
        bool exists = false;
        struct stat st = {};
        resolve_target(file_, field_, exists, st);
    } catch (const InputError&) {
        abandon();
        throw;
    }
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot replace the file", errno);
    temporary_.clear();  // it is the target now
    abandon();
    // Make the rename itself durable; the file is complete either way, so a failure here (a file
    // system without directory fsync) is not an error.
    const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

void write_file_atomically(const fs::path& file, std::string_view text, std::string_view field) {
    AtomicFile out(file, std::string(field));
    out.write(text);
    out.commit();
}

}  // namespace matrvo
