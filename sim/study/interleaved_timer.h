#pragma once
// The bench commands' timer (sim/cli/bench_command.cpp, sim/study/detector_bench.cpp): several
// stages timed round-robin (stage 1, 2, ..., n, then again) so that slow phases of a shared machine
// hit every stage alike; reports the median and the minimum of each, ms.

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace etasim {

class Interleaved {
 public:
  void Add(std::string name, std::function<void()> fn) {
    stages_.push_back({std::move(name), std::move(fn), {}});
  }
  void Run(int reps) {
    for (auto& s : stages_) s.fn();  // warm-up
    for (int r = 0; r < reps; ++r)
      for (auto& s : stages_) {
        const auto t0 = std::chrono::steady_clock::now();
        s.fn();
        s.ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
  }
  double Median(const std::string& name) const { return Stat(name, false); }
  double Min(const std::string& name) const { return Stat(name, true); }

 private:
  struct Stage {
    std::string name;
    std::function<void()> fn;
    std::vector<double> ms;
  };
  double Stat(const std::string& name, bool min) const {
    for (const auto& s : stages_)
      if (s.name == name) {
        std::vector<double> v = s.ms;
        if (v.empty()) throw std::logic_error("stage " + name + " was not run");
        if (min) return *std::min_element(v.begin(), v.end());
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
      }
    throw std::logic_error("no stage " + name);
  }
  std::vector<Stage> stages_;
};

}  // namespace etasim
