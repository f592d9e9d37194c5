// The pipe's own bound for bench/stream: writes BYTES bytes of lines LINE bytes long to standard
// output as LineStream does (the pipe widened to 1 MiB, writes of 1 MiB), from one buffer filled
// once, so that nothing is spent making the lines. What `| cat >/dev/null` takes of this is what
// the pipe costs whatever a planner does (docs/PERFORMANCE.md, "Streaming").
//
//     pipe_bound BYTES LINE | cat >/dev/null

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: pipe_bound BYTES LINE\n");
        return 2;
    }
    const auto total = std::strtoull(argv[1], nullptr, 10);
    const auto line = std::strtoull(argv[2], nullptr, 10);
    if (total == 0 || line == 0) {
        std::fprintf(stderr, "pipe_bound: BYTES and LINE must be positive numbers\n");
        return 2;
    }
    constexpr std::size_t chunk = std::size_t{1} << 20;
    struct stat s {};
    if (::fstat(STDOUT_FILENO, &s) == 0 && S_ISFIFO(s.st_mode)) (void)::fcntl(STDOUT_FILENO, F_SETPIPE_SZ, static_cast<int>(chunk));
    std::string buffer(chunk, 'x');
    for (std::size_t i = line - 1; i < chunk; i += line) buffer[i] = '\n';
    for (unsigned long long written = 0; written < total;) {
        const std::size_t n = total - written < chunk ? static_cast<std::size_t>(total - written) : chunk;
        const ssize_t w = ::write(STDOUT_FILENO, buffer.data(), n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            std::perror("pipe_bound: write");
            return 1;
        }
        written += static_cast<unsigned long long>(w);
    }
    return 0;
}
