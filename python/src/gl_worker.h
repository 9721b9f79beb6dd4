// polyview Python module: the one thread a Renderer's GL context lives on. A GL context is
// current on one thread; Python may call a Renderer from any thread, so every GL call (making
// the context, rendering, dropping renderers) runs here, in the order it was asked for.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace pv::python {

class GlWorker {
 public:
  GlWorker();
  ~GlWorker();  // finishes what was asked, then joins
  GlWorker(const GlWorker&) = delete;
  GlWorker& operator=(const GlWorker&) = delete;

  // Runs `f` on the worker thread and waits for it; its result or exception comes back here.
  template <typename F>
  auto run(F f) -> decltype(f()) {
    auto task = std::make_shared<std::packaged_task<decltype(f())()>>(std::move(f));
    auto result = task->get_future();
    post([task] { (*task)(); });
    return result.get();
  }

 private:
  void post(std::function<void()> job);
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace pv::python
