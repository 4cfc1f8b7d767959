"""Checks that a rendered picture shows something: pvpython check_image.py PNG MIN_FRACTION MIN_COLOURS

Counts, in the picture without its top and bottom 15 % (the title and the colour bar), the
pixels that differ from the white background, and the distinct saturated colours among them
(quantised to 16 levels per channel): a picture of coloured fragments has many, an empty or
grey one none. Exits 1 when the fraction or the number of colours is below the minimum.
"""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

path, min_fraction, min_colours = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
reader = vtkPNGReader()
reader.SetFileName(path)
reader.Update()
image = reader.GetOutput()
width, height, _ = image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
middle = pixels[int(0.15 * height):int(0.85 * height)].reshape(-1, 3).astype(int)
drawn = middle[(middle < 250).any(axis=1)]
fraction = len(drawn) / len(middle)
saturated = drawn[(drawn.max(axis=1) - drawn.min(axis=1)) > 60]
colours = len({tuple(c) for c in (saturated // 16).tolist()})
print("%s: %d x %d, %.2f %% of the pixels drawn, %d distinct saturated colours"
      % (path, width, height, 100 * fraction, colours))
if fraction < min_fraction or colours < min_colours:
    print("FAIL: expected at least %.2f %% drawn and %d colours" % (100 * min_fraction, min_colours))
    sys.exit(1)
