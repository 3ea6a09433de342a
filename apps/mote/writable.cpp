#include "writable.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "mote/io/save.hpp"

namespace mote::cli {

namespace fs = std::filesystem;

std::optional<std::string> cannot_write_in(const fs::path& folder) {
    std::error_code ec;
    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status)) return "the folder " + folder.string() + " does not exist";
    if (!fs::is_directory(status)) return folder.string() + " is not a folder";
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100; ++attempt) {
        char name[64];
        std::snprintf(name, sizeof name, ".mote-write-check.%ld.%u.tmp", static_cast<long>(::getpid()), counter++);
        const std::string probe = (folder / name).string();
        const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd >= 0) {
            ::close(fd);
            ::unlink(probe.c_str());
            return std::nullopt;
        }
        if (errno != EEXIST) {
            return "cannot create a file in the folder " + folder.string() + ": " + std::strerror(errno);
        }
    }
    return "cannot create a file in the folder " + folder.string();
}

std::optional<std::string> not_a_regular_file(const fs::path& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) return std::nullopt;  // absent or regular
    return path.string() + " is " + io::describe_file_type(info.st_mode) +
           ", not a regular file; Mote replaces only regular files";
}

std::optional<std::string> cannot_save_to(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return path.string() + " is a folder";
    if (std::optional<std::string> why = not_a_regular_file(path)) return why;
    return cannot_write_in(path.has_parent_path() ? path.parent_path() : fs::path("."));
}

}  // namespace mote::cli
