# The evaluation library: metrics, statistics, results and their JSON, plots and the report,
# all pure code. test_eval_opencv checks PSNR and SSIM against OpenCV's quality module
# (tests may link OpenCV; engine/ never does).
tessera_add_test(test_eval
  SOURCES ImageMetricsTest.cpp StatisticsTest.cpp CanvasPlotTest.cpp ResultsTest.cpp
  LIBS tessera::eval)

tessera_add_test(test_eval_opencv
  SOURCES OpenCvAgreementTest.cpp
  LIBS tessera::eval ${OpenCV_LIBS})
