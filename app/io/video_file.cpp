#include "app/io/video_file.h"

#include "app/exit_codes.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace cliphud {

std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / "ffmpeg";
        if (access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) {
            return candidate.string();
        }
    }
    return "";
}

void encodeVideo(const std::string& ffmpeg, const std::filesystem::path& folder, int fps,
                 const std::filesystem::path& video) {
    std::filesystem::path partial = video;
    partial.replace_extension(".partial" + video.extension().string());
    std::filesystem::path log = folder / "ffmpeg.log";
    // -xerror: without it ffmpeg exits 0 when the disk fills while it writes the trailer,
    // leaving a cut file that looks complete.
    std::vector<std::string> args = {ffmpeg,
                                     "-y",
                                     "-nostdin",
                                     "-loglevel",
                                     "error",
                                     "-xerror",
                                     "-framerate",
                                     std::to_string(fps),
                                     "-i",
                                     (folder / "frame_%05d.png").string(),
                                     "-vf",
                                     "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                     "-c:v",
                                     "libx264",
                                     "-pix_fmt",
                                     "yuv420p",
                                     partial.string()};
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    // ffmpeg's chatter goes to a log beside the frames, its last line into our error.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t child = 0;
    int spawned = posix_spawn(&child, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        throw OutputError(video.string() + ": cannot start " + ffmpeg);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::error_code ignored;
        std::filesystem::remove(partial, ignored);
        std::ifstream in(log);
        std::string line;
        std::string last;
        while (std::getline(in, line)) {
            if (!line.empty()) {
                last = line;
            }
        }
        throw OutputError(video.string() + ": ffmpeg failed" + (last.empty() ? "" : ": " + last) +
                          " (full log: " + log.string() + ")");
    }
    std::error_code ec;
    std::filesystem::remove(log, ec);
    std::filesystem::rename(partial, video, ec);
    if (ec) {
        throw OutputError(video.string() + ": cannot write the video: " + ec.message());
    }
}

} // namespace cliphud
