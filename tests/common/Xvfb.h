// Xvfb.h: what the window tests share — finding a program on PATH, and an Xvfb server of their own
// on a free display number, stopped when it goes out of scope.
#pragma once
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

namespace abinitio::test {

// Finds an executable on PATH.
inline bool OnPath(const std::string &name) {
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    for (size_t start = 0, end; start <= path.size(); start = end + 1) {
        end = path.find(':', start);
        if (end == std::string::npos) end = path.size();
        std::string file = path.substr(start, end - start) + "/" + name;
        if (access(file.c_str(), X_OK) == 0) return true;
    }
    return false;
}

// An Xvfb server on a free display number, started with -noreset (without it, connections
// made while the server resets after its last client fail now and then). Xvfb picks the number
// itself (-displayfd) and says it once it accepts connections, so tests running side by side
// never share a server.
class Xvfb {
public:
    // Starts the server with one screen of this size and depth, e.g. "640x480x24"; false (and no
    // server left running) if it does not come up within 15 s.
    bool Start(const std::string &screen = "640x480x24") {
        int number[2];
        if (pipe(number) != 0) return false;
        pid = fork();
        if (pid == 0) {
            prctl(PR_SET_PDEATHSIG, SIGTERM);  // a test that crashes leaves no server behind
            close(number[0]);
            std::string fd = std::to_string(number[1]);
            execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-noreset",
                   "-nolisten", "tcp", (char *)nullptr);
            _exit(127);
        }
        close(number[1]);
        std::string text;
        pollfd ready{number[0], POLLIN, 0};
        auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);  // a loaded machine
        while (pid > 0 && std::chrono::steady_clock::now() < deadline) {
            if (poll(&ready, 1, 100) <= 0) continue;
            char c;
            if (read(number[0], &c, 1) != 1 || c == '\n') break;
            text += c;
        }
        close(number[0]);
        if (text.empty()) {
            Stop();
            return false;
        }
        display = ":" + text;
        return true;
    }
    // Stops the server: SIGTERM, then SIGKILL if it has not gone within 5 s.
    void Stop() {
        if (pid > 0) {
            kill(pid, SIGTERM);
            bool gone = false;
            for (int i = 0; i < 100 && !gone; i++) {
                gone = waitpid(pid, nullptr, WNOHANG) == pid;
                if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(50));
            }
            if (!gone) {
                kill(pid, SIGKILL);
                waitpid(pid, nullptr, 0);
            }
        }
        pid = -1;
        display.clear();
    }
    ~Xvfb() { Stop(); }
    std::string display;

private:
    pid_t pid = -1;
};

}  // namespace abinitio::test
