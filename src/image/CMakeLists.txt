articula_module(image)
