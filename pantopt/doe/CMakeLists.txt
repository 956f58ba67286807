pantopt_layer(doe
  SOURCES
    batch_proposal.cpp
    campaign/campaign_spec.cpp
    campaign/campaign_table.cpp
    campaign/design_table.cpp
    campaign/detail/toml_table.cpp
    campaign/evaluator_table.cpp
    campaign/executor_table.cpp
    campaign/problem_table.cpp
    campaign/refine_table.cpp
    campaign/run_campaign.cpp
    campaign/surrogate_table.cpp
    campaign_runner.cpp
    campaign_setup.cpp
    contour_criterion.cpp
    design.cpp
    direction_models.cpp
    evaluation_ledger.cpp
    mismatch_model.cpp
    speed_model.cpp
    stop_reason.cpp
    stored_results_check.cpp
    verification.cpp
  PUBLIC_DEPS pantopt::optimize pantopt::surrogate pantopt::pantograph pantopt::core
  PRIVATE_DEPS Boost::boost tomlplusplus::tomlplusplus
)
