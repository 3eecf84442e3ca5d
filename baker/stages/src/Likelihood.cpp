#include "stages/Likelihood.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <span>

namespace tessera::baker {

double logNormal(double x, double sigma) {
    assert(sigma > 0);
    return -std::log(sigma) - x * x / (2 * sigma * sigma) - 0.5 * std::log(2 * std::numbers::pi);
}

double logGeometric(std::span<const double> errors, size_t pointCount, double sigma) {
    if (pointCount == 0) return 0;
    double sum = 0;
    for (double e : errors) sum += logNormal(e / static_cast<double>(pointCount), sigma);
    return sum;
}

double logPhotometric(double mse, Label label, const LikelihoodOptions& options) {
    const double sigma = label == Label::SWarp ? options.sigmaPhoto : options.sigmaPhotoPlanar;
    return logNormal(mse, sigma);
}

void LabelPosterior::add(Label label, const ViewEvidence& evidence) {
    m_logGeom[labelIndex(label)] += evidence.logGeom;
    m_logPhoto[labelIndex(label)] += evidence.logPhoto;
}

double LabelPosterior::logPosterior(Label label) const {
    const int i = labelIndex(label);
    if (m_impossible[i]) return -std::numeric_limits<double>::infinity();
    double total = 0;
    for (double p : m_options.prior) total += p;
    const double prior = m_options.prior[i] / total;
    if (prior <= 0) return -std::numeric_limits<double>::infinity();
    return m_logGeom[i] + m_logPhoto[i] + std::log(prior);
}

Label LabelPosterior::best() const {
    Label best = kLabelsByCost[0];
    double bestValue = logPosterior(best);
    for (Label l : std::span(kLabelsByCost).subspan(1)) {
        const double v = logPosterior(l);
        if (v > bestValue) {
            best = l;
            bestValue = v;
        }
    }
    return best;
}

}  // namespace tessera::baker
