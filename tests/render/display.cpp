#include "display.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace singletrack::test {

namespace {
pid_t xvfb_pid = 0;
void stop_xvfb() {
  if (xvfb_pid > 0) {
    kill(xvfb_pid, SIGTERM);
    waitpid(xvfb_pid, nullptr, 0);
    xvfb_pid = 0;
  }
}
}  // namespace

bool ensure_display() {
  const char* d = std::getenv("DISPLAY");
  if (d && *d) {
    std::string n = d;
    const auto colon = n.find(':');
    if (colon != std::string::npos &&
        std::filesystem::exists(std::string("/tmp/.X11-unix/X")
                                    .append(n.substr(colon + 1, n.find('.', colon) - colon - 1))))
      return true;
  }
  // A free display number: no lock file.
  int number = 200 + int(getpid() % 600);
  const auto lock = [](int n) {  // appended: GCC 12 warns falsely (-Wrestrict) on "lit" + str
    std::string p = "/tmp/.X";
    return p.append(std::to_string(n)).append("-lock");
  };
  while (std::filesystem::exists(lock(number))) ++number;
  std::string display = ":";
  display.append(std::to_string(number));
  xvfb_pid = fork();
  if (xvfb_pid == 0) {
    const int devnull = ::open("/dev/null", 1);
    if (devnull >= 0) dup2(devnull, 2), dup2(devnull, 1);
    execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
           nullptr);
    _exit(127);
  }
  std::string socket = "/tmp/.X11-unix/X";
  socket.append(std::to_string(number));
  for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!std::filesystem::exists(socket)) {
    std::fprintf(stderr, "render tests: Xvfb did not start (is the xvfb package installed?)\n");
    stop_xvfb();
    return false;
  }
  setenv("DISPLAY", display.c_str(), 1);
  std::atexit(stop_xvfb);
  return true;
}

}  // namespace singletrack::test
