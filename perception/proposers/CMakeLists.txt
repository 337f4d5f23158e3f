# Grasp proposers other than the FCN (issue #8 baselines `pen` and `analytic`): core library,
# no torch, same ports as FcnPredictorBlock (perception/grasp_candidates.h).
target_sources(tracepick PRIVATE
  proposer_inputs.cc
  pen_grasp_proposer.cc
  analytic_grasp_proposer.cc)
