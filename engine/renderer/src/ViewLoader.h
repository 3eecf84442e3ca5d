#pragma once
// CPU side of streaming: decodes views on worker threads, on demand, nearest first. Decoded
// views are kept (they are small next to their GPU copies and SWARP needs them every
// frame); failures are remembered with their reason and never retried (the renderer
// turns them into errors). Labels set by
// setLabels() replace the package's: in a decoded view at once (its batches rebuilt), in a
// view decoded later when it is.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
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
    // Replaces the view's labels (checked against its superpixel count and the label range;
    // `stored` is the package's label count, for a view not decoded yet).
    Status setLabels(int view, std::span<const uint8_t> labels, size_t stored);

private:
    enum class State { Idle, Queued, Decoding, Done, Failed };
    void work();

    std::shared_ptr<const format::PackageReader> m_reader;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    std::deque<int> m_queue;
    std::vector<State> m_state;
    // Mutable here, shared as const: setLabels() edits a view in place when no frame holds
    // it (use_count 1 under the lock), else replaces it with an edited copy.
    std::vector<std::shared_ptr<ViewData>> m_data;
    std::vector<std::string> m_errors;
    std::vector<std::optional<std::vector<uint8_t>>> m_labels;  // set labels, per view
    std::vector<uint64_t> m_labelGeneration;                    // bumped by each setLabels
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

}  // namespace tessera::renderer
