#include "io/csv_lines.h"

#include "nullspace_studio/error.h"

#include <algorithm>
#include <cstring>

namespace nss::detail {

LineReader::LineReader(FILE* f, std::string path, size_t chunk, size_t maxLine)
    : mFile(f), mPath(std::move(path)), mMaxLine(maxLine), mBuf(std::min(chunk, maxLine))
{
}

bool LineReader::fill()
{
    if (mEof) return false;
    if (mPos > 0) {
        std::memmove(mBuf.data(), mBuf.data() + mPos, mEnd - mPos);
        mEnd -= mPos;
        mPos = 0;
    }
    if (mEnd == mBuf.size()) {  // a line longer than the buffer
        if (mBuf.size() >= mMaxLine)
            throw InputError(mPath, mLine + 1, "line is longer than " + std::to_string(mMaxLine >> 20) + " MB: not a text take");
        mBuf.resize(std::min(mBuf.size() * 2, mMaxLine));
    }
    size_t n = std::fread(mBuf.data() + mEnd, 1, mBuf.size() - mEnd, mFile);
    if (n == 0) mEof = true;
    mEnd += n;
    return n > 0;
}

bool LineReader::next(std::string_view& line)
{
    for (;;) {
        const char* start = mBuf.data() + mPos;
        const void* nl = std::memchr(start, '\n', mEnd - mPos);
        if (nl) {
            size_t len = static_cast<const char*>(nl) - start;
            mConsumed += len + 1;
            mPos += len + 1;
            if (len > 0 && start[len - 1] == '\r') --len;
            line = std::string_view(start, len);
            ++mLine;
            mTerminated = true;
            return true;
        }
        if (!fill()) {
            if (mPos == mEnd) return false;
            size_t len = mEnd - mPos;
            const char* s = mBuf.data() + mPos;
            mConsumed += len;
            mPos = mEnd;
            if (len > 0 && s[len - 1] == '\r') --len;
            line = std::string_view(s, len);
            ++mLine;
            mTerminated = false;
            return true;
        }
    }
}

std::vector<std::string> splitCsv(std::string_view line)
{
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        char c = line[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < line.size() && line[i + 1] == '"') { cur += '"'; ++i; }
                else quoted = false;
            } else cur += c;
        } else if (c == '"') quoted = true;
        else if (c == ',') { cells.push_back(std::move(cur)); cur.clear(); }
        else cur += c;
    }
    cells.push_back(std::move(cur));
    return cells;
}

} // namespace nss::detail
