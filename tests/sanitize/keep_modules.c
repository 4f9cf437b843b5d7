// Linked into verstak-cli in the sanitizer build only (VERSTAK_SANITIZE).
//
// LeakSanitizer symbolises a leak's stack when the process exits. A library that was
// dlclose()d before then has no module left to name, so its frames print as
// "<unknown module>" and no suppression can match them (google/sanitizers#89, #899).
// Mesa does exactly that: libGLX_mesa unloads its DRI driver when the X display of a 3D
// render closes, and the driver's globals that still point to its blocks go with it, so
// LSan reported them (368 bytes, cli.dock_network and cli.prs_published). With every
// module kept mapped until exit those blocks are reachable again: no report and no
// suppression, while a real leak in a module would now be reported with its name.
//
// The executable's definition comes before libc's (and ASan's interceptor) for every
// library, because the link exports it (-Wl,--export-dynamic-symbol=dlclose).
int dlclose(void* handle)
{
    (void)handle;
    return 0;
}
