// The translation unit that builds the modules' precompiled header (articula_module.cmake).
