// gl_preload_bench [ROUNDS]: what sim::PreloadGlDriver saves each trial's
// process. A trial runs in a process forked from `spatula run` and makes
// its renderer there (the overhead camera's frame). Each round forks two
// parents, one plain and one that preloads the GL driver, and each of them
// forks a child that creates a Renderer and renders the overhead camera
// once, as a trial's camera does; the child's CPU time (user + system,
// its threads included) is read from wait4. Prints the medians of both and
// of their ratio per round. Figures, not a test: interleaved rounds share
// the machine's drift.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/resources.h"
#include "sim/gl_driver_preload.h"
#include "sim/model_loader.h"
#include "sim/renderer.h"

namespace {

double CpuS(const rusage& u) {
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// In a forked child: the renderer and one overhead frame. Exit 0 on a frame.
[[noreturn]] void RenderOnce(const mjModel* model) {
  spatula::sim::RendererResult made = spatula::sim::Renderer::Create(model);
  if (!made.renderer) _exit(2);
  spatula::sim::DataPtr data = spatula::sim::MakeData(model);
  mj_forward(model, data.get());
  _exit(made.renderer->Render(model, data.get(), "overhead").ok() ? 0 : 3);
}

// Forks a parent (preloading or not) that forks the rendering child and
// writes the child's CPU time, s, to `fd`. Returns the child's CPU time.
double OneRound(const mjModel* model, bool preload) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const pid_t parent = fork();
  if (parent == 0) {
    close(fds[0]);
    if (preload) spatula::sim::PreloadGlDriver();
    const pid_t child = fork();
    if (child == 0) RenderOnce(model);
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    const double cpu_s = WIFEXITED(status) && WEXITSTATUS(status) == 0 ? CpuS(usage) : -1;
    if (write(fds[1], &cpu_s, sizeof cpu_s) != sizeof cpu_s) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  double cpu_s = -1;
  if (read(fds[0], &cpu_s, sizeof cpu_s) != sizeof cpu_s) cpu_s = -1;
  close(fds[0]);
  waitpid(parent, nullptr, 0);
  return cpu_s;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  std::string error;
  const std::string path = spatula::FindResource("sim/models/kitchen.xml");
  spatula::sim::ModelPtr model = spatula::sim::LoadModelFromFile(path, &error);
  if (!model) {
    std::fprintf(stderr, "gl_preload_bench: %s\n", error.c_str());
    return 1;
  }
  std::vector<double> plain, preloaded, ratio;
  for (int r = 0; r < rounds; ++r) {
    plain.push_back(OneRound(model.get(), false));
    preloaded.push_back(OneRound(model.get(), true));
    if (plain.back() <= 0 || preloaded.back() <= 0) {
      std::fprintf(stderr, "gl_preload_bench: a child could not render (no EGL?)\n");
      return 1;
    }
    ratio.push_back(preloaded.back() / plain.back());
  }
  std::printf("first renderer and frame in a forked process, CPU s (median of %d): %.3f plain, %.3f with the "
              "GL driver preloaded in its parent; ratio %.2f (saves %.3f s)\n",
              rounds, Median(plain), Median(preloaded), Median(ratio), Median(plain) - Median(preloaded));
  return 0;
}
