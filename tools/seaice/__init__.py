"""SEAICE's Python tools: side-view floe scenes, parameter sweeps, analysis and plots."""
