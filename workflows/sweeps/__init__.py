"""Sweeps: a spec (spec.py) names decks, variables and analyses; the runner (runner.py) runs them and indexes the products. The spec files (*.toml) live here too."""
