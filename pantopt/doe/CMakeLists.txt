pantopt_layer(doe
  SOURCES
    batch_proposal.cpp
    campaign/campaign_spec.cpp
    campaign_runner.cpp
    campaign_setup.cpp
    contour_criterion.cpp
    design.cpp
    direction_models.cpp
    evaluation_ledger.cpp
    mismatch_model.cpp
    stop_reason.cpp
    stored_results_check.cpp
    verification.cpp
  PUBLIC_DEPS pantopt::optimize pantopt::surrogate pantopt::pantograph pantopt::core
  PRIVATE_DEPS Boost::boost tomlplusplus::tomlplusplus
)
