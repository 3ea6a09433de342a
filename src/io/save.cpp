// Atomic saves and bounded reads (mote/io/save.hpp), on POSIX.

#include "mote/io/save.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "mote/io/limits.hpp"

#include "file_access.hpp"

namespace mote::io {
namespace {

std::string reason() { return std::strerror(errno); }

// Closes on every path out, so an early return cannot leak it.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }
    bool close() {
        const int fd = fd_;
        fd_ = -1;
        return ::close(fd) == 0;
    }

private:
    int fd_;
};

bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

// A new file in `folder`, named after `name`, created exclusively (never an
// existing file) with the permissions the process's umask gives new files.
int create_temporary(const std::filesystem::path& folder, const std::string& name, std::string& temp) {
    static std::atomic<unsigned> counter{0};
    std::random_device entropy;
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, ".%08x%04x.tmp", entropy(), counter++ & 0xFFFFu);
        temp = (folder / ("." + name + suffix)).string();
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) return fd;
    }
    return -1;
}

}  // namespace

std::string describe_file_type(unsigned mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISREG(mode)) return "a regular file";
    return "a special file";
}

SaveResult save_file(const std::filesystem::path& path, std::string_view bytes) {
    const std::string name = path.string();
    auto failed = [&](const std::string& step) {
        return SaveResult{"cannot save " + name + ": " + step + ": " + reason()};
    };

    // Saving through a symbolic link replaces the file it points to and keeps the link.
    std::error_code error;
    const std::filesystem::path target =
        std::filesystem::is_symlink(path, error) ? std::filesystem::weakly_canonical(path, error) : path;
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    // Only a regular file is replaced: renaming over a device (/dev/null for
    // root), a FIFO or a socket would put a plain file in its place.
    struct stat existing {};
    if (::stat(target.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        return SaveResult{"cannot save " + name + ": it is " + describe_file_type(existing.st_mode) +
                          ", not a regular file; Mote replaces only regular files"};
    }
    std::string temp;
    FileDescriptor fd(create_temporary(folder, target.filename().string(), temp));
    if (fd.get() < 0) return failed("cannot create a temporary file in " + folder.string());

    // From here on a failure removes the temporary file; the old one is untouched.
    auto abandon = [&](const std::string& step) {
        SaveResult result = failed(step);
        ::unlink(temp.c_str());
        return result;
    };
    if (::stat(target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode) &&
        ::fchmod(fd.get(), existing.st_mode & 07777) != 0) {
        return abandon("chmod");
    }
    if (!write_all(fd.get(), bytes)) return abandon("write");
    if (::fsync(fd.get()) != 0) return abandon("fsync");
    if (!fd.close()) return abandon("close");
    if (::rename(temp.c_str(), target.c_str()) != 0) return abandon("rename");

    // Make the rename itself durable; the new file is in place either way.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return {};
}

FileContents read_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {{}, std::strerror(errno)};
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) return {{}, "is a directory"};
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return {{}, "cannot tell its size"};
    if (static_cast<std::uint64_t>(size) > max_bytes) {
        return {{}, "too large: " + std::to_string(size) + " bytes, the limit is " + std::to_string(max_bytes)};
    }
    in.seekg(0);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (!in.read(bytes.data(), size)) return {{}, "read failed"};
    return {std::move(bytes), {}};
}

namespace detail {

FileContents read_mote_file(const std::filesystem::path& path) {
    char magic[4] = {};
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) return {{}, std::strerror(errno)};
        in.read(magic, sizeof magic);
    }
    const bool binary = std::string_view(magic, sizeof magic) == "MOTE";
    return read_file(path, binary ? kMaxBinaryBytes : kMaxJsonBytes);
}

}  // namespace detail
}  // namespace mote::io
