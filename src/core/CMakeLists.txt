glint_module(core DEPS Threads::Threads PRIVATE_DEPS PNG::PNG JPEG::JPEG)
