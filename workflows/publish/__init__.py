"""The scorecard and the generated tables and README sections, built from the committed products in results/."""
