/// @file batch/threads.hpp
/// Threading of the batch conversions: a small std::thread pool, header-inline, shared by every
/// batch call of the process.
///
/// Why this mechanism (measured and argued in docs/benchmarks.md): the library is header only
/// and builds with -fno-exceptions, and must thread in all three batch modes (dispatched,
/// inline xsimd, scalar). OpenMP would impose a compile and link flag on every consumer and
/// does not nest well with a caller's own OpenMP or TBB runtime; libstdc++'s parallel
/// algorithms need TBB at link time and give no control of the thread count or of nesting.
/// A pool of std::thread (glibc >= 2.34 needs no -pthread; older toolchains link
/// Threads::Threads) with one lock and a generation counter costs ~10-30 us to wake, which
/// is why spans below parallel_min_elements run serially.
///
/// Thread count of a call, first that applies:
///  1. a batch::thread_limit alive on the calling thread (per call, RAII);
///  2. batch::set_num_threads(n) (per process);
///  3. the environment variable QUATREGION_NUM_THREADS (read once, at the first call);
///  4. std::thread::hardware_concurrency() (asked once, at the first call that needs it: glibc
///     reads /sys for it, about 2 us).
/// No oversubscription: a call made from a pool worker (nested), or while another thread's
/// call holds the pool (a caller that is itself parallel), runs serially on its own thread.
/// Results are bit-identical whatever the thread count: every element is computed by the
/// same kernel on the same data; only where the span is cut changes (at multiples of 64).
///
/// QUATREGION_NO_THREADS (defined alike in every translation unit of a program, before the
/// first include) makes every batch call run on the calling thread: no pool, no std::thread,
/// no read of QUATREGION_NUM_THREADS, and num_threads() is 1. Emscripten without -pthread
/// defines it here by itself: there std::thread cannot start a thread, and the getenv of rule 3
/// makes a standalone WebAssembly module import WASI's environ_get, which the web page's
/// loader does not provide (web/: the page loaded no module; tests/batch/no_threads_test.cpp).
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#if !defined(QUATREGION_NO_THREADS) && defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define QUATREGION_NO_THREADS 1
#endif

#include <atomic>
#include <cstddef>
#include <cstdlib>
#if !defined(QUATREGION_NO_THREADS)
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#define QUATREGION_BATCH_HAVE_GETPID 1
#endif
#endif

namespace quatregion::batch {

/// Spans shorter than this run on the calling thread only, and each thread gets at least
/// this many elements (measured: below ~32k elements the wake-up of a second thread costs
/// more than the half of a quaternion -> Euler span it would take over).
inline constexpr std::size_t parallel_min_elements = std::size_t(1) << 15;

/// A threaded call cuts its span into this many pieces per thread (fewer, the same number
/// for every thread, where pieces would fall below parallel_min_elements), which the threads
/// claim in turn: a thread that the host slows (another process on its core, a VM's stolen
/// time) takes fewer pieces instead of holding the whole call back, at the cost of one claim
/// per piece on a quiet machine (measured in docs/benchmarks.md, sixth pass).
inline constexpr unsigned pieces_per_thread = 4;

/// Largest thread count accepted (larger requests are clipped).
inline constexpr unsigned max_threads = 256;

namespace detail_threads {

inline std::atomic<unsigned>& process_threads() noexcept {
  static std::atomic<unsigned> n{0};  // 0: not set
  return n;
}
inline unsigned& local_threads() noexcept {
  thread_local unsigned n = 0;  // 0: no thread_limit alive
  return n;
}
inline bool& in_worker() noexcept {
  thread_local bool w = false;
  return w;
}

/// QUATREGION_NUM_THREADS as a positive count, or 0 if unset or not a positive integer.
[[nodiscard]] inline unsigned env_threads() noexcept {
  static const unsigned n = [] {
    const char* s = std::getenv("QUATREGION_NUM_THREADS");  // NOLINT(concurrency-mt-unsafe)
    if (s == nullptr || *s == '\0') {
      return 0U;
    }
    unsigned long v = 0;
    for (const char* c = s; *c != '\0'; ++c) {
      if (*c < '0' || *c > '9' || v > max_threads) {
        return *c < '0' || *c > '9' ? 0U : max_threads;
      }
      v = v * 10 + static_cast<unsigned long>(*c - '0');
    }
    return static_cast<unsigned>(v > max_threads ? max_threads : v);
  }();
  return n;
}

}  // namespace detail_threads

/// Sets the process-wide thread count of batch calls (0: back to QUATREGION_NUM_THREADS or
/// the hardware concurrency). 1 makes every call serial.
inline void set_num_threads(unsigned n) noexcept {
  detail_threads::process_threads().store(n > max_threads ? max_threads : n,
                                          std::memory_order_relaxed);
}

/// The thread count a batch call from this thread uses for a large span (>= 1).
[[nodiscard]] inline unsigned num_threads() noexcept {
#if defined(QUATREGION_NO_THREADS)
  return 1U;
#else
  if (const unsigned l = detail_threads::local_threads(); l != 0) {
    return l;
  }
  if (const unsigned p = detail_threads::process_threads().load(std::memory_order_relaxed);
      p != 0) {
    return p;
  }
  if (const unsigned e = detail_threads::env_threads(); e != 0) {
    return e;
  }
  static const unsigned h = [] {
    const unsigned c = std::thread::hardware_concurrency();
    return c == 0 ? 1U : (c > max_threads ? max_threads : c);
  }();
  return h;
#endif
}

/// Per-call thread count: while alive, batch calls made from this thread use `n` threads
/// (1: serial), whatever set_num_threads says. Nests (the innermost wins).
///   { batch::thread_limit one(1); batch::to_euler(q, conv, out); }
class thread_limit {
 public:
  explicit thread_limit(unsigned n) noexcept : previous_(detail_threads::local_threads()) {
    detail_threads::local_threads() = n == 0 ? 1U : (n > max_threads ? max_threads : n);
  }
  ~thread_limit() { detail_threads::local_threads() = previous_; }
  thread_limit(const thread_limit&) = delete;
  thread_limit& operator=(const thread_limit&) = delete;

 private:
  unsigned previous_;
};

}  // namespace quatregion::batch

namespace quatregion::detail {

#if !defined(QUATREGION_NO_THREADS)
/// The process's pool: workers start on first use and live until exit.
class batch_pool {
 public:
  using task_fn = void (*)(const void* ctx, std::size_t begin, std::size_t end) noexcept;

  static batch_pool& instance() noexcept {
    static batch_pool p;
    return p;
  }

  /// Runs fn over [0, n) cut into `parts` pieces at multiples of 64 on `threads` threads (the
  /// caller and threads - 1 workers), the caller taking the first piece and every thread
  /// claiming the next free one when it is done. @return false (nothing run) if the pool is
  /// busy with another caller.
  bool run(task_fn fn, const void* ctx, std::size_t n, unsigned threads, unsigned parts) noexcept {
#if defined(QUATREGION_BATCH_HAVE_GETPID)
    // A child of fork() (e.g. Python multiprocessing) inherits the pool object but not its
    // threads: it runs serially rather than wait for workers that do not exist.
    if (::getpid() != owner_) {
      return false;
    }
#endif
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) {
      return false;
    }
    {
      std::lock_guard<std::mutex> lk(m_);
      while (workers_.size() + 1 < threads) {
        workers_.emplace_back([this] { work(); });
      }
      fn_ = fn;
      ctx_ = ctx;
      n_ = n;
      parts_ = parts;
      threads_ = threads;
      done_ = 0;
      ++generation_;
      const unsigned long long tag = (generation_ & 0xFFFFFFFFULL) << 32;
      ticket_.store(tag | 1U, std::memory_order_relaxed);
      seats_.store(tag, std::memory_order_relaxed);
    }
    wake_.notify_all();
    run_piece(0);
    for (unsigned p; claim(ticket_, generation_, parts, p);) {
      run_piece(p);
      finish_piece();
    }
    std::unique_lock<std::mutex> lk(m_);
    finished_.wait(lk, [this] { return done_ + 1 >= parts_; });
    return true;
  }

  batch_pool(const batch_pool&) = delete;
  batch_pool& operator=(const batch_pool&) = delete;

 private:
  batch_pool() = default;
#if defined(QUATREGION_BATCH_HAVE_GETPID)
  const pid_t owner_ = ::getpid();
#endif
  ~batch_pool() {
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) {
      t.join();
    }
  }

  [[nodiscard]] std::size_t cut(unsigned p) const noexcept {
    const std::size_t blocks = (n_ + 63) / 64;
    const std::size_t b = blocks * p / parts_;
    return b * 64 < n_ ? b * 64 : n_;
  }
  void run_piece(unsigned p) noexcept {
    fn_(ctx_, cut(p), cut(p + 1));
  }
  void finish_piece() noexcept {
    std::lock_guard<std::mutex> lk(m_);
    if (++done_ + 1 >= parts_) {
      finished_.notify_one();
    }
  }

  /// Takes the next number below `limit` from a generation-tagged counter (generation << 32 |
  /// next): the pieces of call `gen` from ticket_, its worker seats from seats_. A worker that
  /// woke late for an earlier call takes nothing of a later one: the counter carries the
  /// call's generation.
  static bool claim(std::atomic<unsigned long long>& counter, unsigned long long gen,
                    unsigned limit, unsigned& taken) noexcept {
    unsigned long long t = counter.load(std::memory_order_relaxed);
    for (;;) {
      if ((t >> 32) != (gen & 0xFFFFFFFFULL) || (t & 0xFFFFFFFFULL) >= limit) {
        return false;
      }
      if (counter.compare_exchange_weak(t, t + 1, std::memory_order_relaxed)) {
        taken = static_cast<unsigned>(t & 0xFFFFFFFFULL);
        return true;
      }
    }
  }

  void work() noexcept {
    batch::detail_threads::in_worker() = true;
    unsigned long long seen = 0;
    std::unique_lock<std::mutex> lk(m_);
    for (;;) {
      wake_.wait(lk, [&] { return stop_ || generation_ != seen; });
      if (stop_) {
        return;
      }
      seen = generation_;
      const unsigned parts = parts_;
      const unsigned seats = threads_ - 1;
      lk.unlock();
      // Only threads - 1 workers join a call (the pool may hold more, from an earlier call
      // that asked for more threads): a worker without a seat claims no piece.
      if (unsigned seat = 0; claim(seats_, seen, seats, seat)) {
        for (unsigned p; claim(ticket_, seen, parts, p);) {
          run_piece(p);
          finish_piece();
        }
      }
      lk.lock();
    }
  }

  std::mutex busy_;  // held by the one call that uses the pool
  std::mutex m_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  std::vector<std::thread> workers_;
  task_fn fn_ = nullptr;
  const void* ctx_ = nullptr;
  std::size_t n_ = 0;
  unsigned parts_ = 1;
  unsigned threads_ = 1;  // of the current call: the caller and threads_ - 1 workers
  std::atomic<unsigned long long> ticket_{0};  // generation << 32 | next piece
  std::atomic<unsigned long long> seats_{0};   // generation << 32 | workers seated so far
  unsigned done_ = 0;  // pieces finished by workers or by the caller after the first
  unsigned long long generation_ = 0;
  bool stop_ = false;
};
#endif  // !QUATREGION_NO_THREADS

/// Runs f(begin, end) over [0, n): serially for small spans, nested calls and a busy pool,
/// else on num_threads() threads. f must be callable concurrently on disjoint ranges.
template <class F>
inline void batch_parallel(std::size_t n, const F& f) noexcept {
#if defined(QUATREGION_NO_THREADS)
  f(std::size_t(0), n);
#else
  if (n < 2 * batch::parallel_min_elements) {  // one piece whatever the count: ask for none
    f(std::size_t(0), n);
    return;
  }
  const unsigned want = batch::num_threads();
  const std::size_t most = n / batch::parallel_min_elements;  // pieces of at least the minimum
  const std::size_t threads = most < want ? most : want;
  if (threads <= 1 || batch::detail_threads::in_worker()) {
    f(std::size_t(0), n);
    return;
  }
  // The same number of pieces for every thread (3 pieces on 2 threads would end a quiet call
  // at 2/3 of the span instead of 1/2).
  const std::size_t per =
      most / threads < batch::pieces_per_thread ? most / threads : batch::pieces_per_thread;
  const std::size_t parts = threads * per;
  const auto trampoline = [](const void* ctx, std::size_t b, std::size_t e) noexcept {
    (*static_cast<const F*>(ctx))(b, e);
  };
  if (!batch_pool::instance().run(trampoline, &f, n, static_cast<unsigned>(threads),
                                  static_cast<unsigned>(parts))) {
    f(std::size_t(0), n);
  }
#endif
}

}  // namespace quatregion::detail
