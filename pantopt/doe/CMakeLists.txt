pantopt_layer(doe
  SOURCES
    campaign/campaign_spec.cpp
    campaign_runner.cpp
    campaign_setup.cpp
    contour_criterion.cpp
    design.cpp
    direction_models.cpp
    evaluation_ledger.cpp
    stored_results_check.cpp
  PUBLIC_DEPS pantopt::optimize pantopt::surrogate pantopt::pantograph pantopt::core
  PRIVATE_DEPS Boost::boost tomlplusplus::tomlplusplus
)
