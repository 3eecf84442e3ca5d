#include "ViewLoader.h"

#include <algorithm>
#include <exception>
#include <new>

#include <fmt/format.h>

#include "tessera/core/Log.h"

namespace tessera::renderer {

ViewLoader::ViewLoader(std::shared_ptr<const format::PackageReader> reader, int threads,
                       uint64_t hostBudgetBytes, bool deviceWarp)
    : m_reader(std::move(reader)),
      m_state(m_reader->viewCount(), State::Idle),
      m_data(m_reader->viewCount()),
      m_errors(m_reader->viewCount()),
      m_labels(m_reader->viewCount()),
      m_labelGeneration(m_reader->viewCount(), 0),
      m_hostBudget(hostBudgetBytes),
      m_bytes(m_reader->viewCount(), 0),
      m_lastUsed(m_reader->viewCount(), 0) {
    m_deviceWarp = deviceWarp;
    for (int i = 0; i < std::max(1, threads); ++i) m_threads.emplace_back([this] { work(); });
}

ViewLoader::~ViewLoader() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (auto& t : m_threads) t.join();
}

void ViewLoader::request(std::span<const int> order) {
    {
        std::lock_guard lock(m_mutex);
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            const int v = *it;
            if (v < 0 || size_t(v) >= m_state.size()) continue;
            if (m_state[size_t(v)] == State::Queued)
                m_queue.erase(std::find(m_queue.begin(), m_queue.end(), v));
            else if (m_state[size_t(v)] != State::Idle)
                continue;
            if (m_state[size_t(v)] == State::Idle) ++m_busy;
            m_state[size_t(v)] = State::Queued;
            m_queue.push_front(v);
        }
    }
    m_wake.notify_all();
}

std::shared_ptr<const ViewData> ViewLoader::get(int view) const {
    std::lock_guard lock(m_mutex);
    if (view < 0 || size_t(view) >= m_data.size()) return nullptr;
    if (m_data[size_t(view)]) m_lastUsed[size_t(view)] = ++m_clock;
    return m_data[size_t(view)];
}

bool ViewLoader::failed(int view) const {
    std::lock_guard lock(m_mutex);
    return view >= 0 && size_t(view) < m_state.size() && m_state[size_t(view)] == State::Failed;
}

std::vector<std::string> ViewLoader::failures() const {
    std::lock_guard lock(m_mutex);
    std::vector<std::string> out;
    for (size_t v = 0; v < m_state.size(); ++v)
        if (m_state[v] == State::Failed) out.push_back(m_errors[v]);
    return out;
}

int ViewLoader::pending() const {
    std::lock_guard lock(m_mutex);
    return m_busy;
}

int ViewLoader::failureCount() const {
    std::lock_guard lock(m_mutex);
    return m_failed;
}

uint64_t ViewLoader::hostBytes() const {
    std::lock_guard lock(m_mutex);
    return m_hostBytes;
}

int ViewLoader::decodedViews() const {
    std::lock_guard lock(m_mutex);
    return m_decoded;
}

uint64_t ViewLoader::decodesDone() const {
    std::lock_guard lock(m_mutex);
    return m_decodesDone;
}

void ViewLoader::trim(std::span<const int> keep) {
    std::lock_guard lock(m_mutex);
    if (m_hostBytes <= m_hostBudget) return;
    std::vector<int> candidates;
    for (size_t v = 0; v < m_state.size(); ++v)
        if (m_state[v] == State::Done && m_data[v].use_count() == 1 &&
            std::find(keep.begin(), keep.end(), int(v)) == keep.end())
            candidates.push_back(int(v));
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
        return std::pair(m_lastUsed[size_t(a)], a) < std::pair(m_lastUsed[size_t(b)], b);
    });
    for (int v : candidates) {
        if (m_hostBytes <= m_hostBudget) break;
        m_data[size_t(v)].reset();
        m_hostBytes -= m_bytes[size_t(v)];
        m_bytes[size_t(v)] = 0;
        m_state[size_t(v)] = State::Idle;
        --m_decoded;
    }
}

void ViewLoader::wait(std::span<const int> views) {
    request(views);
    std::unique_lock lock(m_mutex);
    m_done.wait(lock, [&] {
        return std::all_of(views.begin(), views.end(), [&](int v) {
            return v < 0 || size_t(v) >= m_state.size() || m_state[size_t(v)] == State::Done ||
                   m_state[size_t(v)] == State::Failed;
        });
    });
}

Status ViewLoader::setLabels(int view, std::span<const uint8_t> labels, size_t stored) {
    std::lock_guard lock(m_mutex);
    if (view < 0 || size_t(view) >= m_state.size())
        return makeError("{}: no view {}", m_reader->name(), view);
    const std::string what = fmt::format("{}: view {}", m_reader->name(), view);
    std::shared_ptr<ViewData>& data = m_data[size_t(view)];
    TESSERA_CHECK(checkLabels(data ? data->draws.size() : stored, labels, what));
    if (data) {
        if (data.use_count() > 1) data = std::make_shared<ViewData>(*data);
        rebuildBatches(*data, labels);
        m_hostBytes -= m_bytes[size_t(view)];
        m_bytes[size_t(view)] = hostBytesOf(*data);
        m_hostBytes += m_bytes[size_t(view)];
    }
    m_labels[size_t(view)] = std::vector<uint8_t>(labels.begin(), labels.end());
    ++m_labelGeneration[size_t(view)];
    return {};
}

void ViewLoader::work() {
    for (;;) {
        int view = -1;
        std::optional<std::vector<uint8_t>> labels;
        uint64_t generation = 0;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || !m_queue.empty(); });
            if (m_stop) return;
            view = m_queue.front();
            m_queue.pop_front();
            m_state[size_t(view)] = State::Decoding;
            labels = m_labels[size_t(view)];
            generation = m_labelGeneration[size_t(view)];
        }
        // An exception here would end the process from a worker thread (std::terminate):
        // running out of memory decoding a view is that view's failure, like corrupt bytes.
        Result<std::shared_ptr<ViewData>> data = makeError("view {}: not decoded", view);
        try {
            data = loadViewData(*m_reader, uint32_t(view), labels ? &*labels : nullptr,
                                m_deviceWarp);
        } catch (const std::bad_alloc&) {
            data = makeError("{}: view {}: out of memory decoding it", m_reader->name(), view);
        } catch (const std::exception& e) {
            data = makeError("{}: view {}: {}", m_reader->name(), view, e.what());
        }
        {
            std::lock_guard lock(m_mutex);
            // Labels set while it decoded: the batches follow the newest.
            if (data && m_labelGeneration[size_t(view)] != generation)
                rebuildBatches(**data, *m_labels[size_t(view)]);
            --m_busy;
            if (data) {
                m_data[size_t(view)] = std::move(data).value();
                m_state[size_t(view)] = State::Done;
                m_bytes[size_t(view)] = hostBytesOf(*m_data[size_t(view)]);
                m_hostBytes += m_bytes[size_t(view)];
                m_lastUsed[size_t(view)] = ++m_clock;
                ++m_decoded;
                ++m_decodesDone;
            } else {
                m_errors[size_t(view)] = data.error().message;
                m_state[size_t(view)] = State::Failed;
                ++m_failed;
            }
        }
        m_done.notify_all();
    }
}

}  // namespace tessera::renderer
