"""Geometry and particle generators that decks read: chute and heap STL meshes, chute geometry, the drum's particle sets and clumps."""
