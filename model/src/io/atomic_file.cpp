#include "nullspace_studio/io/atomic_file.h"

#include "nullspace_studio/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace nss {

void writeFileAtomically(const std::string& path, const std::string& content)
{
    std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(path, 0, std::string("cannot write: ") + std::strerror(errno));
    bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (::fsync(::fileno(f)) == 0) && ok;
    int err = errno;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        if (ok) err = errno;
        std::remove(tmp.c_str());
        throw InputError(path, 0, std::string("cannot write: ") + std::strerror(err));
    }
}

} // namespace nss
