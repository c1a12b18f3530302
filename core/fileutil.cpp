#include "core/fileutil.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace lucent {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    auto name = "." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++);
    return path.parent_path() / name;
}

void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw Error(path.string() + ": cannot replace file: " + ec.message());
    }
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& contents) {
    auto dir = path.parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec))
            throw Error(path.string() + ": folder " + dir.string() + " does not exist");
    }
    auto tmp = temporarySibling(path);
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(path.string() + ": cannot write: " + std::strerror(errno));
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            int err = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            throw Error(path.string() + ": write failed: " + std::strerror(err));
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    int synced = ::fsync(fd);
    int syncErr = errno;
    int closed = ::close(fd);  // always, even when fsync failed
    if (synced != 0 || closed != 0) {
        int err = synced != 0 ? syncErr : errno;
        ::unlink(tmp.c_str());
        throw Error(path.string() + ": write failed: " + std::strerror(err));
    }
    commitTemporary(tmp, path);
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open file: " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace lucent
