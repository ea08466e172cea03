# Read by ctest after the discovered tests: the tests that take minutes get a COST (about their
# seconds on the 2-core machine) so that `ctest -j N` starts them first. ctest learns costs from
# its own timing history, but a clean checkout (CI) has none and would start them in discovery
# order, the longest near the end. A renamed test must be renamed here too (ctest says so).
set_tests_properties(EndToEnd2D.CalibratedRomPredictsTheSphPowerAtItsOptimum PROPERTIES COST 400)
set_tests_properties(WaveTankShort2D.HeightPeriodAndReflectionAtTheGaugesBeforeTheFloat
                     PROPERTIES COST 300)
set_tests_properties(HardCases.FloatInTheExtremeWaveStaysStableAndIsUnloaded2D PROPERTIES COST 100)
set_tests_properties(HardCases.FloatOnItsEndStopLeavesAndReentersTheExtremeWave2D
                     PROPERTIES COST 60)
set_tests_properties(BodyScenes.HingedFloatStaysAtItsStillWaterEquilibrium2D PROPERTIES COST 60)
set_tests_properties(ForcedOscillation.RadiationMomentHasAStableFirstHarmonic2D PROPERTIES COST 45)
# the Zhao wedge at dp = 0.0018 m: 906 000 particles, about 2 h single-threaded here
set_tests_properties(WedgeZhao1996.ForceWithinFifteenPercentFromTwoAndAHalfMillisecondsAtFineDp
                     PROPERTIES TIMEOUT 14400)
# four 3D SPH runs side by side per point: hours, above the validation label's 3600 s
set_tests_properties(SpotCheck3D.ShippedCalibrationPredictsSphPowerAtItsOptimum
                     SpotCheck3D.ShippedCalibrationPredictsSphPowerAtItsOptimumT23
                     PROPERTIES TIMEOUT 10800)
