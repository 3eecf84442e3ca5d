#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/Likelihood.h"

using namespace tessera::baker;

TEST(Likelihood, NormalisedGaussianHasTheLogSigmaTerm) {
    EXPECT_NEAR(logNormal(0, 1) - logNormal(0, 0.5), -std::log(2.0), 1e-12);
    EXPECT_LT(logNormal(2, 1), logNormal(1, 1));
}

TEST(Likelihood, PlanarLabelWinsATie) {
    LikelihoodOptions options;
    LabelPosterior posterior(options);
    for (int view = 0; view < 5; ++view) {
        const double mse = 0.004;  // the same quality for every method
        for (Label l : kAllLabels) posterior.add(l, {0.0, logPhotometric(mse, l, options)});
    }
    EXPECT_NE(posterior.best(), Label::SWarp);
    EXPECT_GT(posterior.logPosterior(Label::FPlan), posterior.logPosterior(Label::SWarp));
}

TEST(Likelihood, PlanarLabelLosesWhenItsErrorIsClearlyLarger) {
    LikelihoodOptions options;
    LabelPosterior posterior(options);
    for (int view = 0; view < 5; ++view) {
        posterior.add(Label::FPlan, {0.0, logPhotometric(0.04, Label::FPlan, options)});
        posterior.add(Label::Plan, {0.0, logPhotometric(0.04, Label::Plan, options)});
        posterior.add(Label::SWarp, {0.0, logPhotometric(0.005, Label::SWarp, options)});
    }
    EXPECT_EQ(posterior.best(), Label::SWarp);
}

TEST(Likelihood, PlanWithoutPlaneIsImpossible) {
    LikelihoodOptions options;
    LabelPosterior posterior(options);
    posterior.add(Label::Plan, {10.0, 10.0});  // would win if it were allowed
    posterior.markImpossible(Label::Plan);
    EXPECT_EQ(posterior.best(), Label::FPlan);
    EXPECT_TRUE(std::isinf(posterior.logPosterior(Label::Plan)));
}

TEST(Likelihood, GeometricTermPrefersSmallerReprojection) {
    const double good[] = {0.2, 0.3, 0.1};
    const double bad[] = {3.0, 4.0, 5.0};
    EXPECT_GT(logGeometric(good, 3, 1.0), logGeometric(bad, 3, 1.0));
    EXPECT_EQ(logGeometric({}, 0, 1.0), 0.0);
}

TEST(Likelihood, PriorShiftsTheDecision) {
    LikelihoodOptions options;
    options.prior = {0.0, 0.0, 1.0};  // only SWARP allowed
    LabelPosterior posterior(options);
    for (Label l : kAllLabels) posterior.add(l, {0.0, logPhotometric(0.001, l, options)});
    EXPECT_EQ(posterior.best(), Label::SWarp);
}
