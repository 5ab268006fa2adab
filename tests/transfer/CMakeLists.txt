DEAL_II_PICKUP_TESTS()
dcmpm_share_precompiled_headers()
