"""Nonlinear vibration: forces added to the linear system, their time and frequency response."""
