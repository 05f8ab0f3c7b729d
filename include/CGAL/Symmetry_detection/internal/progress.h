// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_PROGRESS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_PROGRESS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <utility>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The `callback` named parameter of a function, shared by the threads of its
// parallel loops so that it can cancel at any point of them. Any thread may
// report progress as often as it likes (a relaxed load and a clock read):
// the user's callback is called by one thread at a time, at most every
// `period`, and once it has returned false every later question is answered
// false at once, without calling it again: the loops skip what is left and
// the function returns within the period plus its longest single step. The
// fractions it is given never decrease (threads finish steps out of order).
class Progress
{
public:
  typedef std::chrono::steady_clock Clock;
  static constexpr std::chrono::milliseconds period{20};

  explicit Progress(std::function<bool(double)> callback) : m_callback(std::move(callback)) {}

  template <class NamedParameters>
  static Progress of(const NamedParameters& np)
  {
    return Progress(CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>()));
  }

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }

  // `fraction` (in [0, 1]) of the work is done: false if cancelled
  bool operator()(double fraction)
  {
    if(!m_callback || cancelled())
      return !cancelled();
    const auto now = Clock::now();
    if(now - m_last.load(std::memory_order_relaxed) < period)
      return true;
    std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
    if(!lock.owns_lock()) // another thread is asking the callback
      return !cancelled();
    m_last.store(now, std::memory_order_relaxed);
    call(fraction);
    return !cancelled();
  }

  // The same, always calling the callback (the end of a stage), unless
  // cancelled already.
  bool report(double fraction)
  {
    if(!m_callback || cancelled())
      return !cancelled();
    std::lock_guard<std::mutex> lock(m_mutex);
    m_last.store(Clock::now(), std::memory_order_relaxed);
    call(fraction);
    return !cancelled();
  }

  // The callback of a part of the work that takes it from `from` to `to`:
  // the part's own progress in [0, 1] is reported in that range.
  std::function<bool(double)> part(double from, double to)
  {
    return [this, from, to](double x) { return (*this)(from + x * (to - from)); };
  }

  // Counts the steps of a loop of `steps` steps over [from, to] of the work,
  // from any thread.
  class Loop
  {
  public:
    Loop(Progress& progress, double from, double to, std::size_t steps)
        : m_progress(progress), m_from(from), m_to(to), m_steps(steps ? steps : 1)
    {}
    // one more step done: false if cancelled (skip the remaining steps)
    bool step()
    {
      const std::size_t done = m_done.fetch_add(1, std::memory_order_relaxed) + 1;
      return m_progress(m_from + (m_to - m_from) * double(done) / double(m_steps));
    }
    bool cancelled() const { return m_progress.cancelled(); }

  private:
    Progress& m_progress;
    double m_from, m_to;
    std::size_t m_steps;
    std::atomic<std::size_t> m_done{0};
  };

private:
  // (under the mutex; a thread that passed the first test of cancelled()
  // while another thread's call refused must not ask again)
  void call(double fraction)
  {
    if(cancelled())
      return;
    m_reported = (std::max)(m_reported, fraction);
    if(!m_callback(m_reported))
      m_cancelled.store(true, std::memory_order_relaxed);
  }

  std::function<bool(double)> m_callback;
  double m_reported = 0.;
  std::atomic<bool> m_cancelled{false};
  std::atomic<Clock::time_point> m_last{Clock::time_point()};
  std::mutex m_mutex;
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_PROGRESS_H
