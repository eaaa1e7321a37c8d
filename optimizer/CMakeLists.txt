# optimizer/: hf_opt (NLopt and Ipopt drivers). Filled by the optimisation issue.
