#pragma once
// CPU side of streaming: decodes views on worker threads, on demand, nearest first. Decoded
// views are kept (they are small next to their GPU copies and SWARP needs them every
// frame); failures are remembered with their reason and never retried.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "ViewData.h"

namespace tessera::renderer {

class ViewLoader {
public:
    ViewLoader(std::shared_ptr<const format::PackageReader> reader, int threads);
    ~ViewLoader();
    ViewLoader(const ViewLoader&) = delete;
    ViewLoader& operator=(const ViewLoader&) = delete;

    // Queues the views not yet requested, `order` first to last at the front of the queue.
    void request(std::span<const int> order);
    // The decoded view, or null while it is not (yet) decoded or failed.
    std::shared_ptr<const ViewData> get(int view) const;
    bool failed(int view) const;
    std::vector<std::string> failures() const;
    int pending() const;
    // Blocks until each of `views` is decoded or has failed.
    void wait(std::span<const int> views);

private:
    enum class State { Idle, Queued, Decoding, Done, Failed };
    void work();

    std::shared_ptr<const format::PackageReader> m_reader;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    std::deque<int> m_queue;
    std::vector<State> m_state;
    std::vector<std::shared_ptr<const ViewData>> m_data;
    std::vector<std::string> m_errors;
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

}  // namespace tessera::renderer
