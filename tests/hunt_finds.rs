//! Inputs the worst-case hunter (`radcol hunt --kernel collocation --budget N --seed S`)
//! found where radcol's f64 collocation integral was far off, with the route that failed:
//! - needles 1e-8…2.5e-7 wide with p low beside the tip or beside a sliver left by the
//!   tangent-plane clip (relative errors before the graded route: 5.6 (−1.5e-16 against
//!   3.26e-17), 2.2e-3, 4.8e-8, 1.5e-4, 4.5e-1, and a negative value, −9e-16 against 4.1e-18,
//!   which the graded cells then left at 1.4e-9 because their axis ran along the clip's
//!   6e-18-long edge, at an angle to the needle);
//! - the edge tails over a polygon clipped by a nearly normal n_p (0.84 and 2.7e-6: the clip
//!   line's direction kept a normal component ε|⟨n_p, n̂⟩| against an in-plane part of 5e-8);
//! - the kernel-based star beside and over needles, p low or high (8.2e-4, 1.8e-6, 1.2e-8,
//!   1.4e-8), and beside a thin vertex at 3e-12 where the graded cells ran out of budget
//!   (2.2e-7);
//! - from the hunter with rotated, scaled and shifted placements (its triangles had their base
//!   on the x-axis and lay in z = 0 before): the graded cells beside and inside needles whose
//!   edges are off the axes (3.1e-10, 1.4e-10: their cross-section coordinates were rounded
//!   differences of coordinates ~|Δ| against widths of 5e-3 and 7e-6), the edge tails of a
//!   tilted triangle with p 90 above a point 7e-7 from a vertex (3.2e-8: the edges' distances
//!   and ends were measured from p, inconsistently by ε·z through n̂'s rounding) and the
//!   far-field rule over a tilted needle 1.4e-9 wide (3.2e-9: its area was the cross product of
//!   its two long, nearly antiparallel edges), and the altitude split 0.25 beside a fat
//!   triangle that a tilted n_p clipped to a corner 0.015 across (1.06e-14 against a bound
//!   of 1.0e-14: the graded cells now take P* outside at d ≥ diam/4 with z ≤ d/8);
//! - the edge tails 2e-6 beside a corner 1e-7 across that the tangent plane left of a fat
//!   triangle (budget 5000, seed 204 of the hunter before rotations: 4.5e-12 against a bound of
//!   4.7e-13; the graded cells now come first beside any triangle with p low);
//! - the edge tails with P* 3.6e-10 outside a 5.7° vertex and p 7.8e-5 above it (budget 5000,
//!   seed 402 of the rotating hunter: 2.18e-14 against a bound of 1.0e-14; the tails of the
//!   vertex's two edges are O(1) there and cancelled by 88; the star, which loses (d/z)² < 1,
//!   is now taken where P* is outside with d < z unless the tails cancel by at most 8);
//! - the graded cells 6e-11 beside the vertex of a rotated needle 3e-2 × 3e-6 that the tangent
//!   plane clipped to a sliver 2e-17 wide (budget 3000, seed 11: 1.04e-8 against a bound of
//!   3.1e-10): Δ's normal, the cross product of the needle's edges in f64, was off by 2.4e-13,
//!   and P*'s height (from the exact plane) and the cells' frame (from that normal) described
//!   two planes; the normal is now the double-double area vector rounded once;
//! - the graded cells by a needle 2.4e-7 wide that p's tangent plane clips 1.6e-10 from P*
//!   (budget 10000, seed 7, once the hunt's reference was Lambert's formula and budgets of
//!   10⁴ cost seconds: 1.27e-12 against a bound of 1.0e-14): the clip point, interpolated
//!   between vertices 0.5 away, was off the integrand's line g = 0 by ε·0.5, a constant offset
//!   of g on the cells; clip points are now recomputed from P*'s foot on their edge's line,
//!   moving only along the edge (a first version that moved them across too put a sliver
//!   7e-13 wide off by 2.5e-7: the fourth last case);
//! - the kernel-based star with P* inside a sliver 2.5e-9 wide that the tangent plane leaves
//!   of a needle 1.2e-4 wide, 2.9e-6 from the sliver's 8.6e-4-rad vertex, z = 3.2e-6 (1.42e-9
//!   against a bound of 1.0e-14): its parts, moved onto that vertex, are two of angle ~π/2
//!   whose difference is the sliver (the star's measured condition 2.4e6); the graded cells
//!   now take a star whose condition exceeds 16;
//! - beside a corner that the tangent plane cuts off a fat triangle 0.5 from P* (P* just
//!   below the base, z = 2.1e-9): the tails (2.46e-12 against 1.0e-14), which cancelled only
//!   by 4 but bounded the wedge of the corner's vertex by rays the two edges computed in their
//!   own frames, ε apart, against a density there 3400 times I (the tails now come first only
//!   where that condition is small too), and the graded cells (1.37e-12 against 3.0e-13),
//!   whose frame was the local one about the vertex nearest p, 0.3 away, with rounded
//!   differences (coordinates, g and the clip edge's ends now from the input coordinates);
//!   the second last case guards the tails' new ⟨w, n_p⟩ at an edge's ends where p is high;
//! - the graded cells 4.4e-7 from the vertex where the clip edge meets Δ's base (budget
//!   30000, seed 32, found once the tails gave way to the cells by their condition: 5.0e-10,
//!   3.7e-10 with the cells before this change): P* equally near both edges, the cells took the
//!   clip edge as axis, in whose frame the base is a line through vertices 0.5 away rounded by
//!   ε across, and the clip point on it sat 8e-17 off g = 0; a tie now goes to Δ's edge;
//! - the star 1e-8 outside a 3.9° vertex with p 1.2e-8 above (the same hunt, and main's:
//!   1.74e-14 against 1.0e-14): the tails cancelled by 27, the star's parts by 6.6 only but its
//!   kernels lost 1.7e-14; P* outside with the tails rejected now tries the graded cells
//!   before the star (8e-16);
//! - the edge tails 4.2e-5 beside the long edge of a sliver 1.3e-6 high at z = 6.5e-13, with
//!   n_p within 1.2e-8 of −n_q so that the tangent plane clips the sliver 3.5e-5 along (issue
//!   11's hunt at budget 10⁶, seed 41: 8.71e-14 against a bound of 1.4e-14): the edges' tails
//!   cancelled by 1.5 only, but each long edge's two halves about its foot (~8e-17, opposite
//!   signs) and the α, β, γ parts of each half (~2e-16) by 374 in all, which the measure of
//!   |T_e| per edge did not see; the tails' condition now counts every term, and the graded
//!   cells take it (1e-16).
//!
//!
//! And the H kernels' finds (`radcol hunt --kernel H_m_n_p`, `H_FINDS`), against mpmath
//! (reference/gen_hunt_h.py: the inner integral in closed form, the outer by mpmath.quad, at
//! 70 and 100 digits), with the same bound (the input sensitivity of `verify::hunt`, five
//! inputs):
//! - H_{0,0,2} on a needle of b/a = 1.1e-11, P over its middle 0.05 widths above the bottom
//!   edge at z = 0.7 widths (budget 3000, seed 11: 2.29e-14): −Ω ln(z/ℓ) and the long edges'
//!   ln((s+h)/ℓ)Δφ, ~164 each, cancelled to 3.6; the logarithms are now ln((s+h)/z) ≥ 0
//!   (`kernels::h2`);
//! - H_{0,0,2} 0.7 widths below the middle of a needle of b/a = 1.6e-11 at z = 0 (the same
//!   hunt after that fix: 1.60e-14): the two long edges' ln((s+|h|)/ℓ)Δφ, ~80 each, of
//!   opposite signs; outside, the logarithms are now of ratios of the edges' s + |h|;
//! - H_{1,3,4} just outside the right angle of a tall triangle (b/a = 8.9; budget 3000, seed
//!   11: 1.53e-14): the hypotenuse's ∮ η³ν_ξ/D, cancelling the vertical edge's by 36, carried
//!   the 2-ulp rounding of 1/ℓ in its ν and τ³; they are now rounded once from a
//!   double-double 1/ℓ (`kernels::edges`);
//! - H_{0,1,4} beside the 10° vertex (0,0), P 4e-9 diameters from it at z = 3e-14 diameters
//!   (budget 20000, seed 202: 2.62e-14): the closed form's shift H_{0,1} = yH_{0,0} + J_{0,1}
//!   (κ = 14) was kept where the polar split cost more than the far field's cap and the panels
//!   more than their budget; the split is now taken there at any cost (`kernels::farfield`);
//! - H_{0,0,4} and H_{0,1,4} by the apex (0,0) of triangles just thin enough for the needle
//!   route (b/a = 0.113, P 2.9e-4 from the apex at z = 1e-10; b/a = 0.121, P 1.9e-7 from it
//!   at z = 8.3e-7; issue 11: 1.21e-14 and 1.05e-14): the τ panels' Gauss orders took the
//!   outer poles at s_P ± iρ, but on the ray w = θts they lie at
//!   (s_P + θt·w_P ± i·…)/(1 + θ²t²), up to ~θρ towards the panel, and D⁻²'s poles are
//!   double; the orders now see the rays' poles and add 2 nodes for p = 4 (`kernels::needle`);
//! - H_{0,0,4} by the apex of a needle 1.2e11 long (b/a = 0.083, z = 290, P 0.5 outside the
//!   bottom edge; issue 11: 1.21e-14, 3.75e-15 without those 2 nodes): added node by node to
//!   one running total, the far τ panels' terms fell below half its ulp and were lost, all
//!   low; each panel is now summed on its own and the totals with TwoSum (5.9e-16);
//! - H_{1,3,4} by the middle of a tall triangle's short edge (b/a = 8.9 and 9.0, P 2e-15 and
//!   9e-10 b off the edge at z = 1.4e-5 and 5.2e-8 b; seed 202 and issue 11: 1.27e-14 and
//!   1.23e-14): the long edges' ∮ η³ν_ξ/D cancel by ~100, and the hypotenuse's carried 6
//!   ulps from τ_η³ and ½len(t₁+t₂); the boundary integrals' polynomial part is now formed
//!   from the edges' exact Δ and midpoints (`kernels::recursion`; 5.0e-16 and 1.4e-15).
//! - H_{0,0,4}, H_{2,2,4} and H_{0,4,4} just outside the vertex (a, b) of a tall triangle at
//!   z = 0, a = 8.6e13, b/a = 5.7 (budget 20000, seed 5: 9.57e-15, 9.99e-15, 9.90e-15): the
//!   edge sum cancels only 6×, but the hypotenuse's term E (foot of the perpendicular off it,
//!   min|t| = 1.96 s) was 26 ulps off: its θ_s/(s(s+|h|)) and \[W\] cancelled by 13; for
//!   z < |h| it is now a series of non-negative terms (`kernels::stable`; 2.3e-16).
//!
//! The seeds name the hunts that found them. The collocation finds' expected values are
//! Lambert's point-to-polygon formula at 512 bits (`verify::lambert`, which uses no H function
//! and none of the f64 routes); the bound is 1e-14 relative, or 4× the input sensitivity (one
//! ulp of each of the 15 inputs, at 256 bits) where that is larger, as in tests/colloc_mpmath.

use radcol::collocation::{Triangle, integral};
use radcol::geometry::{lift, unit};
use radcol::precision::Precision;
use rug::Float;

mod sensitivity;

type Case = (&'static str, [f64; 3], [f64; 3], [[f64; 3]; 3]);

const FINDS: [Case; 31] = [
    (
        "issue 11, budget 10⁶, seed 41: tails, P* 4.2e-5 beside the long edge of a sliver 1.3e-6 high, z = 6.5e-13, n_p within 1.2e-8 of −n_q, the tangent plane clipping it 3.5e-5 along (cancellation 1.5 between the edges, but the halves of the two long edges about their feet and the α, β, γ parts of each cancelled by 374: 8.71e-14 before, bound 1.4e-14)",
        [
            0.9194391035662381,
            -4.212650902892334e-05,
            6.503176495055246e-13,
        ],
        [
            -7.423534746870037e-09,
            -9.212865776393754e-09,
            -0.9999999999999999,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.8401061535558426, 1.3078133575431589e-06, 0.0],
        ],
    ),
    (
        "hunt page, budget 100000, seed 1: tails, P* 5.5e-4 from the part of a fat triangle a tilted n_p leaves, z = 5.5e-4 (cancellation 48, condition with the ends 171: 2.61e-13 before, bound 1.4e-14)",
        [
            0.49980947078633475,
            -0.00027797831014762044,
            0.0005502037715489513,
        ],
        [
            0.07918654571343924,
            -0.9155996196637436,
            -0.39421672649645567,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.3554086201810101, 0.1579157870997745, 0.0],
        ],
    ),
    (
        "tip of a 3.6e-8 needle, tilted normal (the note's find)",
        [
            -7.723432811273827e-7,
            0.00002912555205464872,
            1.623363090861481e-7,
        ],
        [
            -0.14170996582171605,
            -0.0005020850517918425,
            -0.9899080934598974,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5958827074611597, 3.6387036655701133e-8, 0.0],
        ],
    ),
    (
        "seed 7",
        [
            0.9999999881225634,
            5.081437972857418e-09,
            4.52373079299134e-12,
        ],
        [
            -0.0012870824684412963,
            0.0035617211127470672,
            -0.9999928287550038,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.6473224850771101, 2.5474308228609065e-07, 0.0],
        ],
    ),
    (
        "seed 11",
        [
            7.1831669301708255e-09,
            -1.058826140055855e-09,
            2.305852074514206e-12,
        ],
        [
            -0.0007609051825582474,
            -0.00040447073989333706,
            -0.999999628713293,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.20969658572956276, 4.566647264581608e-05, 0.0],
        ],
    ),
    (
        "seed 1",
        [
            0.9999999999505462,
            5.996887338491945e-10,
            1.6529077934684042e-13,
        ],
        [-0.7997625953867294, 0.2779639991712801, -0.53208627701247],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.4429040692022646, 1.0849181147599877e-08, 0.0],
        ],
    ),
    (
        "seed 2",
        [4.633723735514654e-11, 8.328402281205646e-11, 1e-14],
        [
            -1.3793479858006993e-07,
            -1.493996909956882e-07,
            -0.9999999999999793,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.2746785568031061, 1e-08, 0.0],
        ],
    ),
    (
        "seed 3 (budget 400): 2.2e-10 beside a 1e-8 needle's tip, the clip cutting the tip",
        [-8.066259185061173e-12, 2.2354489416091075e-10, 1e-14],
        [
            1.064875900194359e-05,
            4.900854026268888e-05,
            -0.9999999987423834,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.6761460632343731, 1e-08, 0.0],
        ],
    ),
    (
        "seed 4 (budget 400): tails, clipped, n_p tilted 5e-8",
        [
            0.1614991329214993,
            0.0001804873149892432,
            4.036597614141023e-12,
        ],
        [
            -1.859463851541851e-08,
            4.492669223979589e-08,
            -0.9999999999999988,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.161447200070777, 0.00010674683145968849, 0.0],
        ],
    ),
    (
        "seed 12 (budget 400): tails, clipped, n_p tilted 2.7e-6",
        [
            0.8851075201829482,
            0.004465104445430151,
            5.660518637914585e-11,
        ],
        [
            2.709331734316349e-06,
            -6.635948872517729e-22,
            -0.9999999999963297,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.770212831672205, 0.00891357943056181, 0.0],
        ],
    ),
    (
        "seed 9 (budget 400): star beside a 1e-8 needle's wide end",
        [
            1.000137976603039,
            -0.00016816951806965596,
            3.859899516255798e-05,
        ],
        [
            0.14500051698192398,
            -0.09346225846982002,
            -0.9850074397265715,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.8379732366025266, 1e-08, 0.0],
        ],
    ),
    (
        "seed 5 (budget 400): star, p 2e-3 above, 1.3e-2 beside a 4.9e-8 needle",
        [
            0.43208665747538355,
            0.012589845435805951,
            0.0020365940612605163,
        ],
        [
            2.1378412360264886e-05,
            -3.32179053158073e-05,
            -0.9999999992197671,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.8190994520964905, 4.896485205043886e-08, 0.0],
        ],
    ),
    (
        "budget 1000: star, P* 3e-12 beside a thin vertex at z = 1e-14 (65 graded cells)",
        [9.44953429079861e-13, -3.1986321616444413e-12, 1e-14],
        [
            3.6036599074899035e-05,
            -0.00010413622157293114,
            -0.9999999939285055,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5778351566718596, 0.00024310783739695907, 0.0],
        ],
    ),
    (
        "budget 1000: star, p 0.46 above and 0.29 beside a 1.3e-8 needle, clipped",
        [0.9474990563411173, -0.2869615988112511, 0.46472553087836527],
        [
            0.9888557473343276,
            -0.14820797045144357,
            0.014096398778855228,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.16833917262288578, 1.3093869941438332e-08, 0.0],
        ],
    ),
    (
        "budget 1000: star, P* inside a 1e-8 needle, p 0.26 above",
        [
            0.17006984654217722,
            4.109306545997993e-09,
            0.2625902105209524,
        ],
        [
            -0.9210190222166231,
            -0.38632738577277237,
            -0.049750494641874504,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.3401396933095603, 1e-08, 0.0],
        ],
    ),
    (
        "rotated hunter, budget 400, seed 6 (3-D placement): tails, P* 7e-7 from a vertex with p 90 above (3.2e-8 before)",
        [76.90611754527649, 2790.0641972570447, 2048.7737460843596],
        [
            -0.47664877874230716,
            0.5728493255078888,
            -0.6668205095740711,
        ],
        [
            [34.23933293932655, 2841.342220870228, 1989.0839586427078],
            [-76590.86733360897, 574089.6525722161, 547506.7207905186],
            [-165449.7214957338, 375745.13049735536, 440630.92241842486],
        ],
    ),
    (
        "rotated hunter, budget 400, seed 3 (3-D placement): far field over a 1.4e-9-wide needle (3.2e-9 before)",
        [
            -0.17173070137995594,
            -0.2824412876870331,
            -0.04101787995931555,
        ],
        [0.5340483654640266, 0.8437128930068161, 0.05423004258960555],
        [
            [
                1.2600091863779616e-05,
                0.00017022111155901026,
                0.00011948077115723158,
            ],
            [
                -0.04108433381365678,
                0.02913548382831256,
                -0.027326046007529935,
            ],
            [
                1.2600742403904973e-05,
                0.0001702208921031772,
                0.00011947956543067872,
            ],
        ],
    ),
    (
        "rotated hunter, budget 400, seed 6 (rotated in its plane): graded cells, P* 3e-4 inside a 5e-3-wide needle 1.3e4 long, z = 0.02 (3.1e-10 before)",
        [-6212.433012917667, 3223.6331982463835, 0.020055514998861552],
        [
            6.1393755378396536e-09,
            1.2686527457327603e-08,
            -0.9999999999999998,
        ],
        [
            [63.42527489377579, 44.83863325796088, 0.0],
            [-11723.442224276097, 6015.027805122181, 0.0],
            [-701.4216849170527, 432.2368199100223, 0.0],
        ],
    ),
    (
        "rotated hunter, budget 400, seed 7 (rotated in its plane): graded cells, clipped, 0.18 beside a 7e-6-wide needle (1.4e-10 before)",
        [
            2.1811061614625427,
            -2.7709955404576854,
            5.327053412892075e-06,
        ],
        [
            0.00020876227814350078,
            -0.00016953579437108205,
            -0.9999999638379622,
        ],
        [
            [-0.013550708513104663, 0.05077005862483571, 0.0],
            [4.0371950696667325, -4.660693387079467, 0.0],
            [0.02122051921515663, 0.010338453606730164, 0.0],
        ],
    ),
    (
        "budget 400, seed 4: the altitude split, P* 0.25 beside a fat triangle, z = 1.4e-8, n_p tilted 0.32 clipping it to a 0.015-wide corner (1.06e-14 before, bound 1.0e-14)",
        [
            -0.009899614019547451,
            -0.2528401721405215,
            1.4208803828443124e-08,
        ],
        [
            -0.3080578490927374,
            0.02986151726909534,
            -0.9508988649686905,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.6617959411075827, 0.17295306858897933, 0.0],
        ],
    ),
    (
        "budget 5000, seed 204 (the hunter before rotations): tails, P* 2e-6 beside a corner 1e-7 across that the tangent plane left of a fat triangle, z = 2.2e-13 (4.5e-12 before, bound 4.7e-13)",
        [
            7.194193304988231e-06,
            1.5056149784903242e-05,
            2.171411815137345e-13,
        ],
        [
            -0.0002778114704090186,
            0.0001305933976122632,
            -0.9999999528830746,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.35426305020693377, 0.5578983583895013, 0.0],
        ],
    ),
    (
        "budget 5000, seed 402: tails, P* 5e-10 outside a 5.7° vertex with p 7.8e-5 above it, n_p tilted 60° (2.18e-14 before, bound 1.0e-14)",
        [
            3.4717356462570327e-10,
            3.942028036924383e-10,
            7.78738366753148e-05,
        ],
        [0.2507377584543548, -0.8273175733775825, -0.5026690852498431],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.6368001408576083, 0.0640013394363927, 0.0],
        ],
    ),
    (
        "budget 3000, seed 11: graded, p 6e-11 beside the vertex of a rotated needle 3e-2 long and 3e-6 wide, which the tangent plane leaves as a sliver 2e-17 wide (1.04e-8 before, bound 3.1e-10)",
        [
            -1.989051315058513e-11,
            5.826817956579052e-11,
            1.7055171721540877e-11,
        ],
        [-0.070103124624515, 0.25809652930173616, -0.9635723810281602],
        [
            [0.0, 0.0, 0.0],
            [
                0.02523703920436653,
                -0.022021180566072135,
                -0.007288737840986639,
            ],
            [
                0.005766710526605865,
                -0.005028320086687682,
                -0.0016645458951989101,
            ],
        ],
    ),
    (
        "budget 10000, seed 7 (Lambert's formula as the hunt's reference): graded, a needle 2.4e-7 wide that the tangent plane clips 1.6e-10 from P*, z = 1.7e-13 (1.27e-12 before, bound 1.0e-14)",
        [
            0.49999999978207393,
            -1.569478653949857e-10,
            1.7022453908771205e-13,
        ],
        [
            0.0005167247549084255,
            -0.0012713807561662545,
            -0.9999990582928069,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.8504377154363821, 2.4031624574398256e-07, 0.0],
        ],
    ),
    (
        "graded, P* 2.9e-4 beside a needle 1.2e-8 wide clipped to a sliver 7e-13 wide (a clip point moved across the sliver by 1e-19 put the integral off by 2.5e-7: the clip points move only along their edge)",
        [
            5.201232982195023e-05,
            0.00028396906449533704,
            5.821784828443243e-09,
        ],
        [
            -0.00649481516285076,
            0.00047101069797806484,
            -0.9999787975376891,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5425434409466229, 1.194920923177523e-08, 0.0],
        ],
    ),
    (
        "star: P* inside a sliver 2.5e-9 wide that the tangent plane leaves of a needle 1.2e-4 wide, 2.9e-6 from its 8.6e-4-rad vertex, z = 3.2e-6 (1.42e-9 before, bound 1.0e-14)",
        [
            0.5000000000167099,
            1.5858537249594224e-11,
            3.2358122878133e-06,
        ],
        [
            0.0008568407959469355,
            -0.9999993280528233,
            -0.0007808442559541711,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.4711274914350878, 0.00011883266629630699, 0.0],
        ],
    ),
    (
        "tail: P* 7.9e-5 below the base of a fat triangle whose corner at (1, 0) the tangent plane cuts off, z = 2.1e-9 (2.46e-12 before, bound 1.0e-14)",
        [
            0.49997692595228654,
            -7.889733967965287e-05,
            2.094751874934001e-09,
        ],
        [
            6.363944775680722e-05,
            -0.13364306520895042,
            -0.9910295288595476,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.7778330934656956, 0.09752562071510422, 0.0],
        ],
    ),
    (
        "graded: as the last, n_p slightly different (1.37e-12 before, bound 3.0e-13)",
        [
            0.49997692598185045,
            -7.889723859151505e-05,
            2.0971078559343734e-09,
        ],
        [
            2.1610513423714318e-05,
            -0.13351329690183383,
            -0.991047021630855,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.7778330934656956, 0.09752562071510422, 0.0],
        ],
    ),
    (
        "CI's hunt (budget 10000, seed 3) against a first version of the tails' ⟨w, n_p⟩ from the ends' g: P* 1e-12 beside a vertex, p 1.15 above, where g + zγ cancels from ~1 to 3e-13 (1.43e-3)",
        [
            1.0000000000009568,
            -2.908969113723342e-13,
            1.147758763231131,
        ],
        [
            0.21318854892324984,
            -0.29413250654791534,
            -0.9316848776275376,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.7714829928177311, 0.06955235789556835, 0.0],
        ],
    ),
    (
        "budget 30000, seed 32 (once the tails gave way to the graded cells by their condition): graded, P* 4.4e-7 from the vertex where the clip edge meets the base, z = 1.7e-8, the axis the clip edge by a tie (5.0e-10, bound 1.0e-14)",
        [
            0.5000000704354115,
            -4.2313255403496653e-07,
            1.703401978865327e-08,
        ],
        [
            0.03238974087266426,
            -0.04993489886960286,
            -0.9982271337531775,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.20822043899763726, 0.44282889194145175, 0.0],
        ],
    ),
    (
        "budget 30000, seed 32 (also on main): star, P* 1e-8 outside a 3.9° vertex, p 1.2e-8 above, n_p within 3e-8 of the normal (1.74e-14, bound 1.0e-14)",
        [
            2.3521813783311693e-09,
            1.0721827113705414e-08,
            1.2038557765597634e-08,
        ],
        [
            -2.9889931461354044e-08,
            6.942548330579734e-09,
            -0.9999999999999996,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.9603402607350003, 0.06574780695082069, 0.0],
        ],
    ),
];

fn lambert_512(c: &Case) -> Float {
    let _g = Precision::set(512);
    let v: Vec<[Float; 3]> = c.3.iter().map(lift).collect();
    let t = Triangle::<Float>::from_vertices([v[0].clone(), v[1].clone(), v[2].clone()]).unwrap();
    let np = unit(&lift::<Float>(&c.2)).unwrap();
    radcol::verify::lambert::lambert(&lift(&c.1), &np, &t.n, &t.v)
}

/// The input sensitivity of I at a case (`tests/sensitivity`).
fn sensitivity(c: &Case) -> f64 {
    sensitivity::collocation_sensitivity(c.1, c.2, c.3)
}

fn rel(c: &Case) -> f64 {
    let t = Triangle::from_vertices(c.3).unwrap();
    let got = integral(&c.1, &c.2, &t).unwrap();
    let want = lambert_512(c);
    assert!(want > 0.0, "{}: the reference is positive", c.0);
    let _g = Precision::set(512);
    ((Float::with_val(512, got) - &want).abs() / want).to_f64()
}

#[test]
fn hunter_finds_beside_needle_tips_within_bound() {
    for c in &FINDS {
        let e = rel(c);
        let bound = 1e-14f64.max(4.0 * sensitivity(c));
        eprintln!("{}: {e:.2e} (bound {bound:.1e})", c.0);
        assert!(e <= bound, "{}: {e:.2e} > {bound:.1e}", c.0);
    }
}

/// (what, (m, n, p), [a, b, x, y, z], mpmath's value from reference/gen_hunt_h.py)
type HFind = (&'static str, (u32, u32, u32), [f64; 5], &'static str);

const H_FINDS: [HFind; 15] = [
    (
        "budget 3000, seed 11: needle of aspect 1e11, P over its middle",
        (0, 0, 2),
        [
            227730.34897950463,
            2.6088631981984694e-6,
            113865.17448988016,
            6.269247391724127e-8,
            9.491668500159099e-7,
        ],
        "3.6111597788757709008703168464957199",
    ),
    (
        "budget 3000, seed 11: just outside the right angle of a tall triangle",
        (1, 3, 4),
        [
            20009.401157148855,
            177499.96339392927,
            20009.413717676503,
            -0.03607444694086752,
            3.575163177008469,
        ],
        "543375400.20975946117463655429165487",
    ),
    (
        "budget 3000, seed 11 (after the first fix): 0.7 widths below a needle's middle, z = 0",
        (0, 0, 2),
        [
            13.917267032808398,
            2.241434424125176e-10,
            6.958633516322586,
            -8.217207573066839e-11,
            0.0,
        ],
        "2.702707517485179644766585272051083",
    ),
    (
        "budget 20000, seed 202: beside the 10 degree vertex (0,0), z small",
        (0, 1, 4),
        [
            23848804436.617714,
            4235397537.6012244,
            38.086652114627135,
            86.97925859731184,
            0.000779844206915064,
        ],
        "0.0003225859649949645883086390544149935",
    ),
    (
        "issue 11: b/a = 0.113 by the apex (0,0), needle route",
        (0, 0, 4),
        [
            1.9066200737367451,
            0.216065389768474,
            4.737051794395766e-5,
            2.844857957595547e-4,
            1.073665340627434e-10,
        ],
        "1003312.5891982608716587077903461345",
    ),
    (
        "issue 11: b/a = 0.121 by the apex (0,0), needle route",
        (0, 1, 4),
        [
            2590.5675238314448,
            314.2141220924937,
            1.1384323207497168e-7,
            1.4670646349337584e-7,
            8.290899299822775e-7,
        ],
        "8250.7257090984829920993836486943424",
    ),
    (
        "issue 11: b/a = 0.083 by the apex (0,0), z = 290, needle route",
        (0, 0, 4),
        [
            120527007860.34518,
            10014396181.304346,
            0.24732570677990184,
            -0.5086271112565685,
            289.88378222942504,
        ],
        "0.00000049385159533423865123486479067823384",
    ),
    (
        "issue 11, seed 202: tall triangle, P just above the bottom edge's middle",
        (1, 3, 4),
        [
            7901.954154190755,
            70664.84108192433,
            3950.977077096456,
            1.4646873037614587e-10,
            1.010572716638916,
        ],
        "90312803.612732261331455639759581543",
    ),
    (
        "issue 11: tall triangle 3.1e12 long, P just below the bottom edge's middle",
        (1, 3, 4),
        [
            345920708588.5364,
            3122292250747.141,
            172960353571.3111,
            -2791.974637500508,
            161375.47192371314,
        ],
        "173645901975522347707622.40943237374",
    ),
    (
        "hostile: 1e-160 from the vertex (0,0), outside, z = 0 (subnormal squares: ∞·0 in the edge integral, 3.7e-7 in the logarithms)",
        (0, 0, 2),
        [1.0, 0.5, 0.0, 1e-160, 0.0],
        "171.04107818440564904040630603987206",
    ),
    (
        "hostile: 1e-160 from the vertex (0,0), outside, z = 0, η",
        (0, 1, 2),
        [1.0, 0.5, 0.0, 1e-160, 0.0],
        "0.11157177565710487788314754515491725",
    ),
    (
        "hostile: 1e-160 from the vertex (0,0), outside, z = 0, ξ",
        (1, 0, 2),
        [1.0, 0.5, 0.0, 1e-160, 0.0],
        "0.4636476090008061162142562314612144",
    ),
    (
        "issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14",
        (0, 0, 4),
        [
            85854489783407.89,
            493239561483154.7,
            86884461754888.4,
            494613477373704.0,
            0.0,
        ],
        "1.1060007490935318892211468147958286e-26",
    ),
    (
        "issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14, ξ²η²",
        (2, 2, 4),
        [
            85854489783407.89,
            493239561483154.7,
            86884461754888.4,
            494613477373704.0,
            0.0,
        ],
        "19454652854923556969277700811207.445",
    ),
    (
        "issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14, η⁴",
        (0, 4, 4),
        [
            85854489783407.89,
            493239561483154.7,
            86884461754888.4,
            494613477373704.0,
            0.0,
        ],
        "638051624245874963892267620821121.6",
    ),
];

#[test]
fn hunter_h_finds_within_bound_against_mpmath() {
    use radcol::kernels::{self, Form, Query};
    use radcol::precision::Real;
    use radcol::verify::grid::{HCase, Meta};
    use radcol::verify::hunt;
    use radcol::verify::methods::{Case, Kernel};
    let mut bad = Vec::new();
    for (what, (m, n, p), v, want) in &H_FINDS {
        let q = Query::new(v[0], v[1], v[2], v[3], v[4]);
        let got = kernels::h(*m, *n, *p, &q, Form::Stable).unwrap();
        let _g = Precision::set(256);
        let want = Float::with_val(256, Float::parse(want).unwrap());
        let e = ((Float::with_val(256, got) - &want).abs() / &want).to_f64();
        let case = Case::H(HCase {
            a: v[0],
            b: v[1],
            x: v[2],
            y: v[3],
            z: v[4],
            meta: Meta {
                family: "hunt",
                position: String::new(),
                z_over_size: 0.0,
                aspect: 0.0,
            },
        });
        let k = Kernel::H {
            m: *m,
            n: *n,
            p: *p,
        };
        let sens = hunt::sensitivity(k, &case).expect("a value");
        // the seed-5 finds' input sensitivity (z = 0 at scale 1e14) allows 6e-13; their
        // error was 1e-14 from one edge term's cancellation, and is held to 2e-15 here
        let bound = if what.starts_with("issue 11, seed 5") {
            2e-15
        } else {
            1e-14f64.max(4.0 * sens)
        };
        // the multiple-precision closed form agrees with mpmath's quadrature (35 digits)
        let mp = {
            let f = |x: f64| <Float as Real>::from_f64(x);
            let q = Query::new(f(v[0]), f(v[1]), f(v[2]), f(v[3]), f(v[4]));
            kernels::h(*m, *n, *p, &q, Form::Stable).unwrap()
        };
        let e_mp = ((mp - &want).abs() / &want).to_f64();
        eprintln!("H_{m}_{n}_{p} {what}: f64 {e:.2e} (bound {bound:.1e}), 256 bits {e_mp:.1e}");
        assert!(
            e_mp < 1e-33,
            "{what}: 256-bit closed form {e_mp:.1e} from mpmath"
        );
        if e > bound {
            bad.push(format!("{what}: {e:.2e} > {bound:.1e}"));
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}
