#include "core/fileutil.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"

namespace lucent {

namespace {
std::timed_mutex g_pendingMutex;
std::set<std::string>& pending() {
    static std::set<std::string> p;
    return p;
}
void forget(const std::filesystem::path& tmp) {
    std::lock_guard<std::timed_mutex> lock(g_pendingMutex);
    pending().erase(tmp.string());
}
}  // namespace

std::filesystem::path temporarySibling(const std::filesystem::path& path, const std::string& suffix) {
    static std::atomic<unsigned> counter{0};
    auto name = "." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++) + suffix;
    auto tmp = path.parent_path() / name;
    std::lock_guard<std::timed_mutex> lock(g_pendingMutex);
    pending().insert(tmp.string());
    return tmp;
}

void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        discardTemporary(tmp);
        throw Error(path.string() + ": cannot replace file: " + ec.message());
    }
    forget(tmp);
}

void discardTemporary(const std::filesystem::path& tmp) {
    ::unlink(tmp.c_str());
    forget(tmp);
}

void removePendingTemporaries() {
    if (!g_pendingMutex.try_lock_for(std::chrono::milliseconds(100))) return;
    for (const auto& p : pending()) ::unlink(p.c_str());
    pending().clear();
    g_pendingMutex.unlock();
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
    if (fd < 0) {
        int err = errno;
        forget(tmp);
        throw Error(path.string() + ": cannot write: " + std::strerror(err));
    }
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            int err = errno;
            ::close(fd);
            discardTemporary(tmp);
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
        discardTemporary(tmp);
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

std::filesystem::path cacheDirectory(const std::string& kind) {
    if (auto d = environmentValue("LUCENT_CACHE_DIR"); !d.empty()) return std::filesystem::path(d) / kind;
    if (auto d = environmentValue("XDG_CACHE_HOME"); !d.empty())
        return std::filesystem::path(d) / "lucent" / kind;
    if (auto d = environmentValue("HOME"); !d.empty()) return std::filesystem::path(d) / ".cache" / "lucent" / kind;
    return {};
}

}  // namespace lucent
