#pragma once
// Writing a user's file without ever destroying it. Every file the project writes (scenarios saved
// by the editor, trajectories, PNG pictures and frames, SVG pictures, session recordings) goes
// through this one writer:
//
//   1. The target is checked: if it exists it must be a regular file. A directory, a device node
//      (/dev/full), a FIFO or a socket is refused with an InputError and left alone. A symbolic
//      link to a regular file is written through: the file it points to is replaced, the link
//      stays.
//   2. The bytes go to a new temporary file beside the target, created by mkstemp(3) with the name
//      `<name>.tmp-XXXXXX` (six random characters), so that no existing file, whatever its name,
//      is ever opened, truncated or renamed. It gets the old file's permission bits (a new file:
//      0666 minus the umask).
//   3. commit() writes the rest, fsync(2)s, closes and rename(2)s the temporary over the target,
//      so that the target is at every moment either the complete old file or the complete new
//      one.
//
// On any failure the temporary is removed, the old file is untouched and an InputError names the
// file and the reason (the errno of the call that failed, read right after that call).
// SIGINT, SIGTERM and SIGHUP remove every temporary still open and then end the process as the
// signal would have; a SIGKILL (or a power cut) can leave a `<name>.tmp-XXXXXX` file behind, never
// a damaged target.
#include <filesystem>
#include <string>
#include <string_view>

namespace matrvo {

// Throws InputError(file, field, ...) if `file` exists and is not a regular file (nor a symbolic
// link to one), or cannot be examined.
void check_output_path(const std::filesystem::path& file, std::string_view field = {});

// True if both paths exist and name the same file (same device and inode, links followed).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws InputError(output, field, ...) if `output` is the same file as `input` (an input of the
// same command that writing `output` would destroy). Either may not exist yet.
void refuse_overwriting(const std::filesystem::path& output, const std::filesystem::path& input,
                        std::string_view field = {});

// A file being written: construct (checks the target, creates the temporary), write(), commit().
// Destroyed without commit() (an exception, an early return), it removes its temporary.
class AtomicFile {
  public:
    // Throws InputError naming `file` and `field` (an option such as "--record", or "").
    explicit AtomicFile(const std::filesystem::path& file, std::string field = {});
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Buffered (64 KiB); throws InputError on a failed write (full disk, file size limit).
    void write(std::string_view bytes);
    // Flush, fsync, close, rename over the target. Throws InputError; afterwards nothing to do.
    void commit();

    // The file being replaced (a symbolic link resolved) and the temporary beside it.
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temporary() const { return temporary_; }

  private:
    [[noreturn]] void fail(const std::string& what, int error);
    void write_all(const char* p, std::size_t n);
    void abandon() noexcept;

    std::filesystem::path file_, target_, temporary_;
    std::string field_, buffer_;
    int fd_ = -1;
    int slot_ = -1;  // entry in the signal handler's table of temporaries, -1 if none
};

// The whole of `text` to `file` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& file, std::string_view text,
                           std::string_view field = {});

}  // namespace matrvo
