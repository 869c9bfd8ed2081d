#ifndef ONTOLOGICAL_PLANNER_TERMINATION_SIGNALS_H
#define ONTOLOGICAL_PLANNER_TERMINATION_SIGNALS_H

#include <atomic>
#include <csignal>
#include <functional>
#include <mutex>
#include <pthread.h>
#include <thread>

namespace ontological_planner
{
/**
 * \brief SIGINT and SIGTERM taken by a thread of their own, so that a node can stop the work in progress
 * (a Prolog query, a plan) and answer its pending request before it exits.
 *
 * Construct it first in main, before any other thread exists: it blocks both signals in the calling thread,
 * and the threads started later (ROS's, Prolog's, OMPL's) inherit the mask, so the signals reach only the
 * waiting thread. The node polls received(); onSignal() sets what to do at once, from the waiting thread.
 */
class TerminationSignals
{
public:
  TerminationSignals()
  {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
    waiter_ = std::thread([this] { wait(); });
  }

  ~TerminationSignals()
  {
    exiting_ = true;
    waiter_.join();
  }

  TerminationSignals(const TerminationSignals&) = delete;
  TerminationSignals& operator=(const TerminationSignals&) = delete;

  /** \brief Sets what the waiting thread does when a signal arrives (called with the signal number). */
  void onSignal(std::function<void(int)> action)
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    action_ = std::move(action);
  }

  /** \brief Whether SIGINT or SIGTERM has arrived. */
  bool received() const { return received_ != 0; }

  /** \brief The signal that arrived (0 when none). */
  int signal() const { return received_; }

private:
  void wait()
  {
    const timespec poll{0, 100000000};  // re-check exiting_ every 0.1 s
    while (!exiting_)
    {
      const int sig = sigtimedwait(&signals_, nullptr, &poll);
      if (sig <= 0)
        continue;
      received_ = sig;
      const std::lock_guard<std::mutex> lock(mutex_);
      if (action_)
        action_(sig);
    }
  }

  sigset_t signals_{};
  std::atomic<int> received_{0};
  std::atomic<bool> exiting_{false};
  std::mutex mutex_;
  std::function<void(int)> action_;
  std::thread waiter_;
};

}  // namespace ontological_planner

#endif
