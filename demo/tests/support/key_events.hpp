// A key as SDL delivers it, handed to the app's event handler: the demo tests' keyboard.
#pragma once

#include <SDL2/SDL.h>

#include "drive_app.hpp"

namespace demo_test {

inline void send_key(drive::DriveApp& app, SDL_Scancode sc, bool down, Uint16 mod = 0) {
    SDL_Event e{};
    e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
    e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
    e.key.keysym.scancode = sc;
    e.key.keysym.sym = SDL_GetKeyFromScancode(sc);
    e.key.keysym.mod = mod;
    app.handle_event(e);
}

// Pressed and released.
inline void tap_key(drive::DriveApp& app, SDL_Scancode sc, Uint16 mod = 0) {
    send_key(app, sc, true, mod);
    send_key(app, sc, false, mod);
}

} // namespace demo_test
