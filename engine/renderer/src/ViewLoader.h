#pragma once
// CPU side of streaming: decodes views on worker threads, on demand, nearest first. Decoded
// views are kept while they fit the host budget; beyond it, trim() drops the least recently
// used ones that the caller does not need (a view drawn this frame, resident on the GPU, or
// held by a frame is never dropped), so a walk through a capture of any length holds a
// bounded set. A dropped view decodes again when it is requested again. Failures are
// remembered with their reason and never retried (the renderer turns them into errors). Labels set by
// setLabels() replace the package's: in a decoded view at once (its batches rebuilt), in a
// view decoded later when it is.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "FrameCore.h"

namespace tessera::renderer {

class ViewLoader {
public:
    // `deviceWarp`: decode the device solve's records too (loadViewData).
    ViewLoader(std::shared_ptr<const format::PackageReader> reader, int threads,
               uint64_t hostBudgetBytes = UINT64_MAX, bool deviceWarp = true);
    ~ViewLoader();
    ViewLoader(const ViewLoader&) = delete;
    ViewLoader& operator=(const ViewLoader&) = delete;

    // Queues the views not yet requested, `order` first to last at the front of the queue.
    void request(std::span<const int> order);
    // The decoded view, or null while it is not (yet) decoded or failed.
    std::shared_ptr<const ViewData> get(int view) const;
    bool failed(int view) const;
    std::vector<std::string> failures() const;
    int failureCount() const;
    int pending() const;
    // Drops least recently used decoded views outside `keep` until the decoded views fit the
    // host budget (or only kept and held ones are left).
    void trim(std::span<const int> keep);
    uint64_t hostBytes() const;     // of the decoded views
    int decodedViews() const;
    uint64_t decodesDone() const;   // views decoded since open (a dropped one again counts again)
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
    bool m_deviceWarp = true;
    std::vector<std::string> m_errors;
    std::vector<std::optional<std::vector<uint8_t>>> m_labels;  // set labels, per view
    std::vector<uint64_t> m_labelGeneration;                    // bumped by each setLabels
    uint64_t m_hostBudget = UINT64_MAX;
    std::vector<uint64_t> m_bytes;             // per decoded view: hostBytesOf
    mutable std::vector<uint64_t> m_lastUsed;  // per view: m_clock at its last get()
    mutable uint64_t m_clock = 0;
    uint64_t m_hostBytes = 0;
    int m_decoded = 0, m_failed = 0, m_busy = 0;  // Done, Failed, Queued or Decoding views
    uint64_t m_decodesDone = 0;
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

}  // namespace tessera::renderer
