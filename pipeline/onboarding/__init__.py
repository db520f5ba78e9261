"""Onboarding from static sequences: object masks from images, intrinsics and poses alone."""
