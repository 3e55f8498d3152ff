// The one source of the precompiled-header targets carena_pch and carena_test_pch
// (cmake/pch.cmake): they exist to build the header that the other targets reuse.
