#pragma once
// A parallel loop over [begin, end) on TBB's threads where the frame core is built with them
// (TESSERA_FRAME_TBB, the native build), else a plain loop (the WebAssembly build has no
// threads). Every caller writes each index's result to its own place, so the output is the
// same either way.

#if TESSERA_FRAME_TBB
#include <tbb/parallel_for.h>
#endif

namespace tessera::frame {

template <class Index, class Body>
void parallelFor(Index begin, Index end, const Body& body) {
#if TESSERA_FRAME_TBB
    tbb::parallel_for(begin, end, body);
#else
    for (Index i = begin; i < end; ++i) body(i);
#endif
}

}  // namespace tessera::frame
