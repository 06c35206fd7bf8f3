"""The path-traced reference of svogi's scenes (Mitsuba 3) and the image error against it.

mitsuba_render: the Mitsuba variant, the svogi_spot emitter, rendering in passes with a cache.
image_error:    FLIP (LDR and HDR), relative MSE, SSIM and mean-brightness ratio of an image.
"""
