#pragma once
// Buffered line reading and quote-aware CSV splitting for the take readers (internal).
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace nss::detail {

// Reads a file line by line through a large buffer; lines are views valid until the next call. A line
// longer than maxLine (a binary file, a take cut into one line) is an InputError naming `path`.
class LineReader
{
public:
    LineReader(FILE* f, std::string path, size_t chunk = size_t(8) << 20, size_t maxLine = size_t(64) << 20);
    // Next line without its "\r\n" / "\n"; false at end of file.
    bool next(std::string_view& line);
    long lineNumber() const { return mLine; }
    // Whether the last line returned ended with a newline (false: the file was cut off there).
    bool lastLineTerminated() const { return mTerminated; }
    size_t bytesConsumed() const { return mConsumed; }

private:
    bool fill();
    FILE* mFile;
    std::string mPath;
    size_t mMaxLine;
    std::vector<char> mBuf;
    size_t mPos = 0, mEnd = 0, mConsumed = 0;
    long mLine = 0;
    bool mEof = false, mTerminated = true;
};

// Splits one CSV line into cells, honouring double quotes ("" inside quotes is a quote).
std::vector<std::string> splitCsv(std::string_view line);

} // namespace nss::detail
