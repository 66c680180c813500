#include "util/AtomicFile.h"

#include "util/InputError.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace loft {

namespace {
// Writes all of `text` to fd; false with errno set on failure (EIO for a write of nothing).
bool writeAll(int fd, const std::string& text)
{
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            if (n == 0)
                errno = EIO;
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}
// Every piece from `next`, written to fd; false with errno set on failure.
bool writePieces(int fd, const std::function<bool(std::string&)>& next)
{
    std::string piece;
    while (next(piece)) {
        if (!writeAll(fd, piece))
            return false;
        piece.clear();
    }
    return true;
}
// The one implementation of both writers: writeContent(fd) writes the text, false with errno set
// on failure.
void replaceFile(const std::string& userPath, const std::function<bool(int fd)>& writeContent)
{
    auto fail = [&](const std::string& what, int err) {
        throw InputError({userPath, 0, "file"}, what + ": " + std::strerror(err));
    };
    // A pipe, terminal or device (--csv /dev/stdout, /dev/null) is written to, not replaced:
    // there is no file to keep, and renaming over it would replace the device itself.
    struct stat target {};
    if (::stat(userPath.c_str(), &target) == 0 && !S_ISREG(target.st_mode) && !S_ISDIR(target.st_mode)) {
        const int fd = ::open(userPath.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0)
            fail("cannot open", errno);
        const bool ok = writeContent(fd);
        const int err = errno;
        ::close(fd);
        if (!ok)
            fail("cannot write", err);
        return;
    }
    // Saving through a symbolic link replaces the file it points to, not the link.
    std::string path = userPath;
    struct stat link {};
    if (::lstat(userPath.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
        char* real = ::realpath(userPath.c_str(), nullptr);
        if (real) {
            path = real;
            std::free(real);
        }
    }
    // A temporary file beside the target, so that the final rename stays on one file system
    // (POSIX rename() replaces the target atomically). Created with mode 0666 so that the umask
    // applies as for any new file; an existing file's mode is copied below.
    static std::atomic<unsigned> counter{0};
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0)
        fail("cannot create a temporary file beside it", errno);
    auto abandon = [&](const std::string& what) {
        const int err = errno;
        if (fd >= 0)
            ::close(fd);
        ::unlink(tmp.c_str());
        fail(what, err);
    };
    struct stat old {};
    if (::stat(path.c_str(), &old) == 0 && ::fchmod(fd, old.st_mode & 07777) != 0)
        abandon("cannot set the permissions of the temporary file");
    if (!writeContent(fd))
        abandon("cannot write");
    if (::fsync(fd) != 0)
        abandon("cannot write");
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0)
        abandon("cannot write");
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        abandon("cannot replace the file");
    // Make the rename itself durable; a failure here no longer risks either version.
    const auto slash = path.find_last_of('/');
    const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    const int dirFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        ::fsync(dirFd);
        ::close(dirFd);
    }
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& text)
{
    replaceFile(path, [&](int fd) { return writeAll(fd, text); });
}

void writeFileAtomically(const std::string& path, const std::function<bool(std::string& piece)>& next)
{
    replaceFile(path, [&](int fd) { return writePieces(fd, next); });
}

} // namespace loft
