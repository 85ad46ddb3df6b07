#pragma once
// Errors the core reports to its callers; the CLI turns them into exit codes and one-line messages.
#include <stdexcept>
#include <string>

namespace nss {

// A problem with an input file: names the file and (where known, >0) the line.
class InputError : public std::runtime_error
{
public:
    InputError(std::string file, long line, const std::string& what)
        : std::runtime_error(what), mFile(std::move(file)), mLine(line) {}
    const std::string& file() const { return mFile; }
    long line() const { return mLine; }
    // "FILE:LINE: what" (or "FILE: what" without a line), as INTERFACES.md prescribes.
    std::string message() const
    {
        return mFile + (mLine > 0 ? ":" + std::to_string(mLine) : std::string()) + ": " + what();
    }

private:
    std::string mFile;
    long mLine;
};

// The job could not be done with valid input (nothing fits, too few samples): exit status 1.
class JobError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

// The operator cancelled a long job (the editor's Cancel); nothing it would have produced is kept.
class Cancelled : public std::runtime_error
{
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace nss
