#pragma once
// Per-fragment blending weights in the style of unstructured lumigraph rendering (Buehler et
// al. 2001). Written in plain float arithmetic with
// fixed-size arrays and no library calls beyond sqrt/acos/min/max, so that the blend shader
// can mirror it line by line (shaders/ must keep the same constants).

#include <array>
#include <cstddef>

namespace tessera::ibr {

inline constexpr int kMaxBlendViews = 8;

struct Vec3f {
    float x = 0, y = 0, z = 0;
};

// Penalty of input view i for a fragment at world point `point`:
//   P = angle(point -> inputCentre, point -> novelCentre)            [radians, 0..pi]
//     + resolutionWeight * max(0, |point - inputCentre| - |point - novelCentre|)
//                        / |point - inputCentre|                     [0..1)
// The second term penalises input views farther from the point than the novel camera (less
// resolution), relative so that it is scale-free. Degenerate rays (zero length) give 0 for
// their term. Safe for any finite input.
float blendPenalty(const Vec3f& point, const Vec3f& inputCentre, const Vec3f& novelCentre,
                   float resolutionWeight = 0.1f);

// Near its own camera a view's weight grows as Buehler et al.'s 1 / P does, so that at an
// input camera the blend gives that view's photo back (their "epipole consistency"):
// blendWeights multiplies by 1 + kEpipolePenalty / P. The factor is 2 at this penalty (about
// 3 degrees) and tends to 1 beyond it, where the blend is the plain 1 - P / P_thresh one.
// A small penalty leaves held-out views far from the input cameras as they are and helps
// those near the input path; a larger one starts to cost the real captures (the sweep is in
// docs/quality-decomposition.md).
inline constexpr float kEpipolePenalty = 0.05f;
float epipoleFactor(float penalty);  // 1 + kEpipolePenalty / max(P, 1e-6)

// k-nearest weights from penalties (count <= kMaxBlendViews): the k best views (ties to the
// lower index) get w = (1 - P / P_thresh) epipoleFactor(P), with P_thresh the (k+1)-th
// smallest penalty, or the largest plus 1e-3 when there are at most k views; the others get
// 0; weights are normalised to sum to 1. When all chosen weights vanish (equal penalties)
// the views tied with the best share equally. count == 0 writes nothing. Returns the number
// of non-zero weights. `confidence`, when given (count values in (0, 1]), scales each chosen
// view's weight before the normalisation (blendConfidence): of the k chosen, the views whose
// superpixel explains the other photos better weigh more; the choice itself is by penalty.
int blendWeights(const float* penalties, int count, int k, float* weights,
                 const float* confidence = nullptr);

// The blend confidence of a fragment from the photo-consistency of the superpixel it comes
// from: the RMS colour error (colour in [0, 1]) of its surface mapped into the bake's target
// views, over the pixels that land visible there (format::SuperpixelRecord::photoError).
// exp(-rms^2 / kConfidenceMse): 1 for a surface that explains the others' colours, 0.37 at
// an RMS of 0.1 (25 levels of 255), 0.02 at 0.2. A negative error (not evaluated) gives 1:
// nothing says the surface is wrong. Misplaced superpixels (a wrong depth) are what it
// finds: their colours land on other things in the other views.
inline constexpr float kConfidenceMse = 0.01f;
float blendConfidence(float rmsError);

// How opaque a pixel is over the hole fill, from the views blendWeights blended there (count
// values each: weights, confidences, penalties): of the views with a non-zero weight, the
// highest 1 - (1 - confidence) * min(1, penalty / kOpacityFadePenalty); 0 when none has a
// weight. A pixel that some consistent view draws is opaque; one that only a misplaced
// fragment covers is mostly the fill around it (where nothing can say what is there, a smooth
// guess scores better than a wrong picture). Near its own camera a view's fragments are
// opaque whatever their confidence: there any depth gives its photo back.
inline constexpr float kOpacityFadePenalty = 0.05f;  // about 3 degrees
float blendOpacity(const float* weights, const float* confidence, const float* penalties, int count);

// The opacity factor of a pixel whose surface only one of the frame's views draws (the one
// candidate that passes the blend's depth test), with that view's penalty: no other view
// confirms what it shows there, so the hole fill (a local average, mostly of that same
// view's pixels) takes 1 - kLoneViewOpacity of it, faded in with the penalty as blendOpacity
// is, so that at its own camera the view stays its photo. On the shared captures what lone
// views draw wrong costs more than the detail they draw right (docs/quality-decomposition.md).
inline constexpr float kLoneViewOpacity = 0.25f;
float loneViewOpacity(float penalty);

// How much the blended views agree on a pixel's colour, as a factor of its opacity over the
// hole fill: exp(-spread / (3 kAgreementMse)), spread = sum_i w_i |c_i - c|^2 over the views'
// colours c_i (RGB in [0, 1]) with the blend weights w_i (normalised) and the blended colour
// c. 1 where they agree; e^-1 at an RMS spread of 0.055 per channel (14 levels of 255). Where
// two views disagree one of them is wrong (misregistered, or seeing something else), and a
// local average of the neighbourhood (the fill) is the better guess than their mix; ULR's
// wider blend smooths such pixels the same way. `exposures` (count, or null: all 1): each
// view's exposure (renderer ViewInfo::exposure), divided out of its colour first, so that
// two photos of one surface at different exposures agree (docs/quality-decomposition.md).
inline constexpr float kAgreementMse = 0.003f;
float blendAgreement(const float* weights, const Vec3f* colours, int count, const Vec3f* exposures = nullptr);

// blendConfidence quantised as the layers carry it (shaders/SharedTypes.h
// kFullConfidence): 1..kFullConfidenceCode.
inline constexpr int kFullConfidenceCode = 63;
int blendConfidenceCode(float rmsError);

// The surface a pixel shows, from the depths of the frame's layers there (count <=
// kMaxBlendViews; an uncovered layer holds +infinity or any value >= 1e30): the nearest depth
// that another layer agrees with, |a - b| <= tolerance * min(a, b), so that one view's
// misplaced fragment in front does not hide the surface the other views draw; where no two
// layers agree, the nearest. The blend then keeps the layers with depth in
// [surface, surface * (1 + tolerance)]. Returns >= 1e30 where no layer covers the pixel.
float blendSurfaceDepth(const float* depths, int count, float tolerance);

// The visibility test. A view sees past a world point where all it draws at the point's
// pixel lies farther: its nearest depth there, in its own camera (renderer ViewDepthImage),
// more than `tolerance` (relative) behind the point's depth in that camera. A negative
// `viewNearest` (nothing with depth there) says nothing.
bool seesPast(float viewNearest, float pointDepth, float tolerance);

// A fragment that refutingViews(layers) of the frame's other views see past is empty space (a
// misplaced fragment, in front of the surface or agreed on by two layers alike), unless its
// own superpixel explained the other photos at bake time: blend confidence (blendConfidence)
// at least kRefutableConfidence. The views' depth is their superpixels' planes, which miss
// thin and poorly reconstructed objects (a tree trunk, a tractor), and a well-explained
// fragment there is the better witness. One view alone does not refute: its geometry may be
// the wrong one, and two without the confidence refute surfaces that are there. In frames of
// more layers, at least half of the other views (rounded down): fewer refute too much of
// what a wide frame draws (the measurements are in docs/quality-decomposition.md).
inline constexpr int kRefutingViews = 2;
inline constexpr float kRefutableConfidence = 0.5f;
int refutingViews(int layers);  // max(kRefutingViews, (layers - 1) / 2)
bool refutedFragment(int viewsSeeingPast, int layers, float confidence);

// blendSurfaceDepth with the visibility test; `refuted` (count flags) marks the layers whose
// fragment is refuted (refutedFragment). Where the layers disagree (a fragment in
// front of blendSurfaceDepth's surface, or farther than its tolerance behind it), the surface
// is the nearest fragment that another layer agrees with and that is not refuted, else the
// nearest not refuted; where all are refuted, or the layers agree, blendSurfaceDepth's.
float blendVisibleSurfaceDepth(const float* depths, int count, float tolerance,
                               const bool* refuted);

}  // namespace tessera::ibr
