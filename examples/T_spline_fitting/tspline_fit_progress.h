// Progress of tspline_fit on stderr: a bar that redraws itself on a terminal, one line per
// stage otherwise (logs, CI), and the stage timings at the end.
#ifndef TSPLINE_FIT_PROGRESS_H
#define TSPLINE_FIT_PROGRESS_H

#include <CGAL/T_spline_fitting/Fitting_visitor.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <unistd.h>

namespace tspline_fit {

class Progress_printer : public CGAL::T_spline_fitting::Default_fitting_visitor
{
public:
  explicit Progress_printer(bool quiet) : quiet_(quiet), terminal_(::isatty(2) != 0) {}

  void stage_started(const std::string& stage) override
  {
    stage_ = stage;
    last_percent_ = -1;
    last_line_ = std::chrono::steady_clock::now();
    if(!quiet_ && !terminal_)
      std::cerr << "[tspline_fit] " << stage << " ...\n";
    if(terminal_)
      progress(0);
  }

  void stage_finished(const std::string& stage, double seconds) override
  {
    if(quiet_)
      return;
    if(terminal_)
      std::cerr << "\r\033[K";
    char buf[160];
    std::snprintf(buf, sizeof buf, "[tspline_fit] %-28s %8.2f s\n", stage.c_str(), seconds);
    std::cerr << buf;
  }

  bool progress(double fraction) override
  {
    if(quiet_)
      return true;
    const int percent = int(fraction * 100 + 0.5);
    if(!terminal_)
    {
      // A log gets a line per tenth of the stage, and one at least every half minute, so that a
      // long fit shows that it is alive.
      const auto now = std::chrono::steady_clock::now();
      if((percent / 10 > last_percent_ / 10 && percent >= 10) || now - last_line_ > std::chrono::seconds(30))
      {
        std::cerr << "[tspline_fit] " << stage_ << " " << percent << "%\n";
        last_line_ = now;
        last_percent_ = percent;
      }
      return true;
    }
    if(percent == last_percent_)
      return true;
    last_percent_ = percent;
    const int width = 30, filled = percent * width / 100;
    std::cerr << "\r\033[K[tspline_fit] " << stage_ << " [" << std::string(std::size_t(filled), '#')
              << std::string(std::size_t(width - filled), '.') << "] " << percent << "%" << std::flush;
    return true;
  }

private:
  bool quiet_, terminal_;
  std::string stage_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point last_line_;
};

} // namespace tspline_fit

#endif // TSPLINE_FIT_PROGRESS_H
