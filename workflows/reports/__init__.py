"""The studies' reports: each turns a study's committed runs into its tables and figures."""
