#pragma once
// Files the command line writes (-o, --draw), written so that a user's file is never left
// partial or truncated: the output goes to a new file beside the target, which is flushed to
// disk and renamed over the target only when complete, so a full disk, an error or Ctrl-C
// leave the old file (or none) in place. Targets that are not regular files (a terminal,
// /dev/null, a pipe) are written directly, since a rename would replace the device itself.
// Every write error is an InputError naming the file (exit status 2).

#include <memory>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace aoplan::cli {

class OutputFile {
public:
    // `path` "-" or empty: standard output. `inputs`: the files the command reads; naming one
    // as the output is refused (it would be replaced by a result of another kind).
    explicit OutputFile(std::string path, const std::vector<std::string>& inputs = {});
    ~OutputFile();  // without commit(): the temporary file is removed, the target untouched
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    [[nodiscard]] std::ostream& stream();
    // Where another program may write the result itself (Graphviz's dot -o): the temporary file.
    // Empty for standard output.
    [[nodiscard]] const std::string& write_path() const { return write_path_; }
    [[nodiscard]] bool to_stdout() const { return target_.empty(); }
    [[nodiscard]] const std::string& target() const { return target_; }

    // Flushes, checks and syncs what was written, then renames it over the target.
    void commit();

private:
    [[noreturn]] void fail(const std::string& what) const;
    [[noreturn]] void write_failed(int error) const;

    std::string target_;      // the file the user named; empty for standard output
    std::string write_path_;  // the temporary file, or the target when it is not a regular file
    std::string final_;       // what the temporary file is renamed to: the target, through links
    bool temporary_ = false;
    bool committed_ = false;
    // Writes straight to the file descriptor, so that the error of a failed write (a full disk)
    // is known and `fsync` applies to what was written.
    class FileBuffer : public std::streambuf {
    public:
        explicit FileBuffer(int fd);
        ~FileBuffer() override;
        FileBuffer(const FileBuffer&) = delete;
        FileBuffer& operator=(const FileBuffer&) = delete;
        [[nodiscard]] int error() const { return error_; }
        bool close();  // flushes and closes; false (and error()) on failure

    protected:
        int_type overflow(int_type c) override;
        std::streamsize xsputn(const char* s, std::streamsize n) override;
        int sync() override;

    private:
        bool drain();
        int fd_;
        int error_ = 0;
        std::unique_ptr<char[]> buffer_;
    };

    std::unique_ptr<FileBuffer> buffer_;
    std::ostream file_{nullptr};
};

}  // namespace aoplan::cli
