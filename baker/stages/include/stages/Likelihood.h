#pragma once
// The probability model of the MAP selection (paper Eq. 10-13): per superpixel and label, a
// geometric term (how far the method moves the superpixel's real points from where they
// really project) and a photometric term (colour MSE of the re-rendered superpixel), each a
// normalised Gaussian, summed in log space over the views the superpixel is visible in.

#include <array>
#include <limits>
#include <span>

#include "stages/Labels.h"

namespace tessera::baker {

struct LikelihoodOptions {
    // Geometric sigma in pixels, applied to e_X / |X_s| (paper Eq. 12).
    double sigmaGeom = 1.0;
    // Photometric sigma on the colour MSE (RGB in [0, 1]) for SWARP (Eq. 13).
    double sigmaPhoto = 0.04;
    // The same for FPLAN and PLAN: smaller, so that a planar method wins a tie. The -log(sigma)
    // of the normalised Gaussian is what makes it win (docs/baking.md). With a ratio of 2, a
    // planar method wins equal errors up to an MSE of about 0.027 (RMS 0.16).
    // Defaults chosen on the synthetic street against its ground-truth classes
    // (docs/selection-tuning.md).
    double sigmaPhotoPlanar = 0.02;
    // Prior p(l) for FPLAN, PLAN, SWARP, MESH (normalised internally). The paper's three are
    // uniform; MESH is 0 by default, so the selection does not choose it: it renders barely
    // better for a much longer frame (docs/quality-decomposition.md). Its grids are still
    // baked, for mesh mode, the editor and a bake with a MESH prior > 0; a label with prior 0
    // is not scored (its terms are stored as for a superpixel without a grid).
    std::array<double, kLabelCount> prior{1.0, 1.0, 1.0, 0.0};
};

// log N_sigma(x) of a normalised, zero-mean Gaussian: -log(sigma) - x^2 / (2 sigma^2) - log(2 pi)/2.
double logNormal(double x, double sigma);

// One target view's evidence for one label.
struct ViewEvidence {
    double logGeom = 0;   // sum over the real points seen in the target view
    double logPhoto = 0;  // log N(MSE)
    // The MSE over the evaluated pixels that land visible inside the target, without the
    // outside penalty: how well the label's surface explains the target's colours there
    // (the runtime's blend confidence). -1 when none lands inside.
    double visibleMse = -1;
};

// Eq. 12 for one label in one target view: errors are the pixel distances between where the
// method moves each real point and where the point projects. pointCount is |X_s| (all real
// points of the superpixel).
double logGeometric(std::span<const double> errors, size_t pointCount, double sigma);

// Eq. 13: the photometric term of an MSE for a label.
double logPhotometric(double mse, Label label, const LikelihoodOptions& options);

// Accumulates the evidence of every target view and gives the MAP label.
class LabelPosterior {
public:
    explicit LabelPosterior(const LikelihoodOptions& options) : m_options(options) {}

    void add(Label label, const ViewEvidence& evidence);
    // A label that cannot be used at all (PLAN without a plane, MESH without a grid): p = 0.
    void markImpossible(Label label) { m_impossible[labelIndex(label)] = true; }

    double logGeom(Label label) const { return m_logGeom[labelIndex(label)]; }
    double logPhoto(Label label) const { return m_logPhoto[labelIndex(label)]; }
    // log p(l | ...) up to a constant: -infinity for impossible labels.
    double logPosterior(Label label) const;
    // argmax; ties go to the cheaper label (kLabelsByCost: FPLAN < PLAN < MESH < SWARP).
    Label best() const;

private:
    LikelihoodOptions m_options;
    std::array<double, kLabelCount> m_logGeom{};
    std::array<double, kLabelCount> m_logPhoto{};
    std::array<bool, kLabelCount> m_impossible{};
};

}  // namespace tessera::baker
