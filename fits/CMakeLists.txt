# deckwake_fits: estimation and every Ceres problem. Depends on the engine, never the reverse.
add_library(deckwake_fits welch.cpp chi_square.cpp psd_fit.cpp psd_fit_json.cpp fluctuation_psd.cpp spectral_filter_realization.cpp von_karman_filter_design.cpp spatial_correlation.cpp trim.cpp linearization.cpp band_rms.cpp pilot_loop_analysis.cpp pilot_gain_synthesis.cpp)
target_link_libraries(deckwake_fits PUBLIC deckwake_engine Eigen3::Eigen Ceres::ceres TBB::tbb)
