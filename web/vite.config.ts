// Builds the console into COXSWAIN_WEB_OUT (the CMake build sets it to
// <build>/web/dist, which coxswain-server serves) or web/dist.
import { defineConfig } from "vite";

export default defineConfig({
  base: "./",
  build: {
    outDir: process.env.COXSWAIN_WEB_OUT ?? "dist",
    emptyOutDir: true,
    sourcemap: true,
    chunkSizeWarningLimit: 800,
  },
});
