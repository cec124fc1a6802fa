#pragma once
// The system's font configuration, read on another thread while Qt starts.
//
// Why: Qt reads fontconfig's configuration (some fifty XML files and the font caches, 6-7 ms here) the
// first time a text is laid out, on the GUI thread, in the middle of drawing the first chart or window.
// fontconfig keeps one configuration for the process and builds it safely from any thread, so reading it
// beside Qt's own start-up takes that time off the GUI thread (an export of every example 2-3 ms shorter,
// side by side). Qt must then find it read: where Qt gets there first, both read it at once and one copy is
// dropped, which costs the GUI thread the whole reading again (seen with strace: Qt began 17 ms after the
// thread, halfway through). So the GUI thread waits for the thread before its first text.
namespace ascent::ui {

/// Starts reading the font configuration on a thread of its own and returns at once. Call once, first
/// thing in main(), where the process will draw text.
void startReadingFontConfiguration();

/// Returns when the configuration is read: at once when it is, or when no reading was started. Call before
/// the first text is laid out or the first font is resolved, from the thread that started the reading (the
/// GUI thread; the two are not safe to call from different threads at once).
void finishReadingFontConfiguration();

} // namespace ascent::ui
