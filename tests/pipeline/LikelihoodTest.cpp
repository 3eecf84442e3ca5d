#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "stages/Likelihood.h"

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
    posterior.markImpossible(Label::Mesh);  // no depth grid
    EXPECT_EQ(posterior.best(), Label::SWarp);
}

TEST(Likelihood, MeshIsNotChosenByDefault) {
    LikelihoodOptions options;
    LabelPosterior posterior(options);
    for (Label l : kAllLabels) posterior.add(l, {0.0, logPhotometric(0.04, l, options)});
    posterior.add(Label::Mesh, {0.0, 100.0});  // far better, but its prior is 0
    EXPECT_NE(posterior.best(), Label::Mesh);
    EXPECT_TRUE(std::isinf(posterior.logPosterior(Label::Mesh)));
}

TEST(Likelihood, MeshSitsBetweenPlanAndSwarpInCost) {
    LikelihoodOptions options;
    options.prior = {1.0, 1.0, 1.0, 1.0};
    // A tie of all four: FPLAN. A tie of PLAN and MESH only: PLAN; of MESH and SWARP: MESH.
    auto bestOf = [&](std::initializer_list<Label> allowed, double mse) {
        LabelPosterior posterior(options);
        for (Label l : kAllLabels) {
            if (std::find(allowed.begin(), allowed.end(), l) == allowed.end()) posterior.markImpossible(l);
            // The same photometric value for every label (the planar sigma for all).
            posterior.add(l, {-1.0, logPhotometric(mse, Label::Plan, options)});
        }
        return posterior.best();
    };
    EXPECT_EQ(bestOf({Label::FPlan, Label::Plan, Label::SWarp, Label::Mesh}, 0.01), Label::FPlan);
    EXPECT_EQ(bestOf({Label::Plan, Label::Mesh}, 0.01), Label::Plan);
    EXPECT_EQ(bestOf({Label::SWarp, Label::Mesh}, 0.01), Label::Mesh);
    // A clearly better MESH beats PLAN; MESH is scored with the planar sigma.
    LabelPosterior posterior(options);
    posterior.markImpossible(Label::SWarp);
    for (int view = 0; view < 4; ++view) {
        posterior.add(Label::FPlan, {0.0, logPhotometric(0.03, Label::FPlan, options)});
        posterior.add(Label::Plan, {0.0, logPhotometric(0.02, Label::Plan, options)});
        posterior.add(Label::Mesh, {0.0, logPhotometric(0.004, Label::Mesh, options)});
    }
    EXPECT_EQ(posterior.best(), Label::Mesh);
    EXPECT_DOUBLE_EQ(logPhotometric(0.01, Label::Mesh, options), logPhotometric(0.01, Label::Plan, options));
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
    options.prior = {0.0, 0.0, 1.0, 0.0};  // only SWARP allowed
    LabelPosterior posterior(options);
    for (Label l : kAllLabels) posterior.add(l, {0.0, logPhotometric(0.001, l, options)});
    EXPECT_EQ(posterior.best(), Label::SWarp);
}
