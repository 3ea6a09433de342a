// The filter's kernel, included by collider_grid.cpp once per instruction
// set (KERNEL_ATTR: the target attribute; KERNEL_NAME: the suffix), as
// free_update_kernel.inl is. Selects only, so the loop vectorises on AVX2
// (the columns' spans gathered); the flags are the same either way.

template <bool RadiusColumn, bool Dead, bool Back>
KERNEL_ATTR void KERNEL_NAME(near_pass)(const NearMap& m, const PathColumns& p, std::uint32_t begin, std::uint32_t end,
                                        std::uint32_t* __restrict flags) {
    const float* __restrict sx = p.sx;
    const float* __restrict sy = p.sy;
    const float* __restrict sz = p.sz;
    const float* __restrict x = p.x;
    const float* __restrict y = p.y;
    const float* __restrict z = p.z;
    const float* __restrict radius = p.radius.data;
    const std::uint8_t* __restrict dead = p.dead;
    const float* __restrict ux = p.ux;
    const float* __restrict uy = p.uy;
    const float* __restrict uz = p.uz;
    const float back = p.back;
    const float* __restrict low = m.low.data();
    const float* __restrict high = m.high.data();
    const float radius_constant = p.radius.constant, limit = m.limit, inv = m.inverse_cell;
    const float ox = m.origin.x, oz = m.origin.z, nx = m.nx, nz = m.nz;
    const std::uint32_t px = m.px;
    for (std::size_t i = begin; i < end; ++i) {
        const float r = RadiusColumn ? radius[i] : radius_constant;
        const float ax = Back ? sx[i] - ux[i] * back : sx[i];
        const float ay = Back ? sy[i] - uy[i] * back : sy[i];
        const float az = Back ? sz[i] - uz[i] * back : sz[i];
        const float lox = lesser(ax, x[i]) - r, hix = greater(ax, x[i]) + r;
        const float loy = lesser(ay, y[i]) - r, hiy = greater(ay, y[i]) + r;
        const float loz = lesser(az, z[i]) - r, hiz = greater(az, z[i]) + r;
        // Masks as unsigned words, not bools: GCC 12 vectorises a bool made
        // from a gathered value in no vector mode.
        const std::uint32_t wide = ((hix - lox > limit) | (hiz - loz > limit)) ? 1u : 0u;
        // The low corner's column from the padding (-1 .. n-1 on each axis is
        // in the map); floor by truncation and a correction below zero.
        const float fx = (lox - ox) * inv, fz = (loz - oz) * inv;
        const std::uint32_t in = ((fx >= -1.0f) & (fx < nx) & (fz >= -1.0f) & (fz < nz)) ? 1u : 0u;
        const float cx = in != 0 ? fx : 0.0f, cz = in != 0 ? fz : 0.0f;
        const int tx = static_cast<int>(cx), tz = static_cast<int>(cz);
        const int lx = tx - (cx < static_cast<float>(tx) ? 1 : 0) + 1;
        const int lz = tz - (cz < static_cast<float>(tz) ? 1 : 0) + 1;
        const std::uint32_t column = static_cast<std::uint32_t>(lz) * px + static_cast<std::uint32_t>(lx);
        const std::uint32_t meets = ((loy <= high[column]) & (hiy >= low[column])) ? 1u : 0u;
        const std::uint32_t live = Dead ? (dead[i] == 0 ? 1u : 0u) : 1u;
        flags[i - begin] = live & (wide | (in & meets));
    }
}
