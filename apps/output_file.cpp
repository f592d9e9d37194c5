#include "output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>

#include <fmt/format.h>

#include "aoplan/errors.hpp"

namespace aoplan::cli {

namespace {

namespace fs = std::filesystem;

std::string reason(int error) { return error != 0 ? fmt::format(" ({})", std::strerror(error)) : std::string(); }

// A name beside the target that no other process uses: created with O_EXCL, mode 0666 less the
// umask, as the target itself would be.
int create_beside(const fs::path& target, std::string& name) {
    std::random_device seed;
    std::mt19937_64 random(seed());
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate =
            target.parent_path() / fmt::format(".{}.aoplan-{:012x}", target.filename().string(), random() & 0xffffffffffffULL);
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) {
            name = candidate.string();
            return fd;
        }
    }
    errno = EEXIST;
    return -1;
}

}  // namespace

constexpr std::size_t buffer_bytes = std::size_t{1} << 16;

OutputFile::FileBuffer::FileBuffer(int fd) : fd_(fd), buffer_(std::make_unique<char[]>(buffer_bytes)) {
    setp(buffer_.get(), buffer_.get() + buffer_bytes);
}

OutputFile::FileBuffer::~FileBuffer() {
    if (fd_ >= 0) ::close(fd_);
}

bool OutputFile::FileBuffer::drain() {
    const char* next = pbase();
    while (next < pptr() && error_ == 0) {
        const ssize_t n = ::write(fd_, next, static_cast<std::size_t>(pptr() - next));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) error_ = n < 0 ? errno : EIO;
        else next += n;
    }
    setp(buffer_.get(), buffer_.get() + buffer_bytes);
    return error_ == 0;
}

OutputFile::FileBuffer::int_type OutputFile::FileBuffer::overflow(int_type c) {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
    }
    return traits_type::not_eof(c);
}

std::streamsize OutputFile::FileBuffer::xsputn(const char* s, std::streamsize n) {
    std::streamsize done = 0;
    while (done < n) {
        if (pptr() == epptr() && !drain()) break;
        const std::streamsize room = std::min<std::streamsize>(epptr() - pptr(), n - done);
        traits_type::copy(pptr(), s + done, static_cast<std::size_t>(room));
        pbump(static_cast<int>(room));
        done += room;
    }
    return done;
}

int OutputFile::FileBuffer::sync() { return drain() ? 0 : -1; }

bool OutputFile::FileBuffer::close() {
    drain();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 && error_ == 0) error_ = errno;
    return error_ == 0;
}

OutputFile::OutputFile(std::string path, const std::vector<std::string>& inputs) {
    if (path.empty() || path == "-") return;
    target_ = std::move(path);
    std::error_code ec;
    // Through a symbolic link, the file it names is replaced and the link kept.
    fs::path real = fs::canonical(target_, ec);
    if (ec) real = fs::absolute(target_);
    for (const std::string& input : inputs) {
        if (input.empty() || input == "-") continue;
        if (fs::equivalent(input, real, ec) && !ec)
            fail(fmt::format("it is also an input of the command ({}): write the output to another file", input));
    }
    struct stat s {};
    const bool exists = ::stat(real.c_str(), &s) == 0;
    if (exists && S_ISDIR(s.st_mode)) fail("it is a directory: name a file to write");
    int fd = -1;
    if (exists && !S_ISREG(s.st_mode)) {
        write_path_ = real.string();
        fd = ::open(write_path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    } else {
        fd = create_beside(real, write_path_);
        temporary_ = fd >= 0;
        if (fd >= 0 && exists) (void)::fchmod(fd, s.st_mode & 07777);
        final_ = real.string();
    }
    if (fd < 0) fail("cannot write the file" + reason(errno));
    buffer_ = std::make_unique<FileBuffer>(fd);
    file_.rdbuf(buffer_.get());
}

OutputFile::~OutputFile() {
    if (temporary_ && !committed_) {
        buffer_.reset();
        ::unlink(write_path_.c_str());
    }
}

std::ostream& OutputFile::stream() { return to_stdout() ? std::cout : file_; }

void OutputFile::commit() {
    if (to_stdout() || committed_) return;  // standard output is checked when the command ends
    file_.flush();
    if (!buffer_->close()) write_failed(buffer_->error());
    if (temporary_) {
        // On disk before the rename: after a crash the target is the old file or the new one.
        // (Reopened: the descriptor written through is closed, and another program may have
        // written the file, as Graphviz's dot does.)
        const int fd = ::open(write_path_.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0 || ::fsync(fd) != 0) {
            const int error = errno;
            if (fd >= 0) ::close(fd);
            write_failed(error);
        }
        ::close(fd);
        if (std::rename(write_path_.c_str(), final_.c_str()) != 0) write_failed(errno);
        committed_ = true;
        const int dir = ::open(fs::path(final_).parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dir >= 0) {
            (void)::fsync(dir);  // best effort: the rename itself is done
            ::close(dir);
        }
    }
    committed_ = true;
}

void OutputFile::fail(const std::string& what) const { throw InputError(target_, "", what); }

void OutputFile::write_failed(int error) const {
    fail("the file could not be written" + reason(error) +
         (temporary_ ? (fs::exists(final_) ? "; it was left as it was" : "; nothing was left in its place")
                     : std::string()));
}

}  // namespace aoplan::cli
