! Raw Fortran 2003 interface to the fretwear C API: one bind(C) interface per
! function of include/fretwear.h, constants as parameters with the header's
! values. Handles are type(c_ptr) passed by value; strings come back as C
! pointers (see fw_c_string in module fretwear for a Fortran string).
module fretwear_c
  use, intrinsic :: iso_c_binding
  implicit none
  private :: c_int, c_double, c_size_t, c_ptr, c_char, c_funptr

  ! status codes (FW_STATUS_LIST)
  integer(c_int), parameter :: FW_OK = 0, FW_ERR_NULL = 1, FW_ERR_BAD_PARAM = 2, &
    FW_ERR_MISSING_PARAM = 3, FW_ERR_UNKNOWN_KEY = 4, FW_ERR_MESH = 5, &
    FW_ERR_NO_CONVERGENCE = 6, FW_ERR_STEP_REJECTED = 7, FW_ERR_SINGULAR = 8, &
    FW_ERR_NOMEM = 9, FW_ERR_BAD_ARGUMENT = 10, FW_ERR_DOMAIN = 11
  ! unit systems (fw_units)
  integer(c_int), parameter :: FW_UNITS_DIMENSIONLESS = 0, FW_UNITS_SI = 1
  ! parameter keys (fw_param)
  integer(c_int), parameter :: FW_P_BAR = 0, FW_Q_BAR = 1, FW_KW_BAR = 2, &
    FW_D_BAR = 3, FW_KAPPA_BAR = 4, FW_KT_BAR = 5, FW_GAMMA = 16, FW_MU = 17, &
    FW_E = 32, FW_NU = 33, FW_R = 34, FW_D = 35, FW_P = 36, FW_Q_STAR = 37, &
    FW_KW = 38, FW_KAPPA = 39, FW_KT = 40, FW_NODES = 64, FW_SCHEME = 65, &
    FW_RTOL = 66, FW_ATOL = 67, FW_MESH_REFINE = 68
  ! time schemes (fw_scheme)
  integer(c_int), parameter :: FW_SCHEME_TRAPEZOID = 0, FW_SCHEME_BDF2 = 1
  ! fields (fw_field)
  integer(c_int), parameter :: FW_FIELD_PRESSURE = 0, FW_FIELD_SHEAR = 1, &
    FW_FIELD_SLIP = 2, FW_FIELD_WEAR = 3, FW_FIELD_SIGMA_XX = 4
  ! scalars (fw_scalar)
  integer(c_int), parameter :: FW_SCALAR_N = 0, FW_SCALAR_A = 1, &
    FW_SCALAR_C_STAR = 2, FW_SCALAR_W = 3, FW_SCALAR_W_REMOVED = 4, &
    FW_SCALAR_A0 = 5, FW_SCALAR_A_INF = 6, FW_SCALAR_W_INF = 7, &
    FW_SCALAR_W_REMOVED_INF = 8, FW_SCALAR_P_MAX = 9, FW_SCALAR_P_MIN_RAW = 10, &
    FW_SCALAR_A0_DISCRETE = 11, FW_SCALAR_DN_LAST = 12, &
    FW_SCALAR_NEWTON_ITERS = 13, FW_SCALAR_N_STEADY = 14, FW_SCALAR_STEPS = 15, &
    FW_SCALAR_REJECTED = 16, FW_SCALAR_ITERATIONS = 17, &
    FW_SCALAR_FACTORIZATIONS = 18, FW_SCALAR_NODES = 19
  ! kinds of error estimate (fw_error_kind)
  integer(c_int), parameter :: FW_ERROR_TIME = 0, FW_ERROR_MESH = 1, &
    FW_ERROR_TOTAL = 2

  interface
    function fw_strerror(status) bind(C, name="fw_strerror")
      import :: c_int, c_ptr
      integer(c_int), value :: status
      type(c_ptr) :: fw_strerror
    end function
    function fw_version_number() bind(C, name="fw_version_number")
      import :: c_int
      integer(c_int) :: fw_version_number
    end function
    function fw_version_string() bind(C, name="fw_version_string")
      import :: c_ptr
      type(c_ptr) :: fw_version_string
    end function

    function fw_params_create(units, out) bind(C, name="fw_params_create")
      import :: c_int, c_ptr
      integer(c_int), value :: units
      type(c_ptr) :: out
      integer(c_int) :: fw_params_create
    end function
    subroutine fw_params_destroy(prm) bind(C, name="fw_params_destroy")
      import :: c_ptr
      type(c_ptr), value :: prm
    end subroutine
    function fw_params_set(prm, key, value) bind(C, name="fw_params_set")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: prm
      integer(c_int), value :: key
      real(c_double), value :: value
      integer(c_int) :: fw_params_set
    end function
    function fw_params_get(prm, key, value) bind(C, name="fw_params_get")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: prm
      integer(c_int), value :: key
      real(c_double) :: value
      integer(c_int) :: fw_params_get
    end function
    function fw_param_bounds(key, lo, hi) bind(C, name="fw_param_bounds")
      import :: c_int, c_double
      integer(c_int), value :: key
      real(c_double) :: lo, hi
      integer(c_int) :: fw_param_bounds
    end function
    function fw_param_name(key) bind(C, name="fw_param_name")
      import :: c_int, c_ptr
      integer(c_int), value :: key
      type(c_ptr) :: fw_param_name
    end function
    function fw_params_errmsg(prm) bind(C, name="fw_params_errmsg")
      import :: c_ptr
      type(c_ptr), value :: prm
      type(c_ptr) :: fw_params_errmsg
    end function

    function fw_case_create(prm, out) bind(C, name="fw_case_create")
      import :: c_int, c_ptr
      type(c_ptr), value :: prm
      type(c_ptr) :: out
      integer(c_int) :: fw_case_create
    end function
    function fw_case_create_for_mesh_tol(prm, N, mesh_tol, out) &
        bind(C, name="fw_case_create_for_mesh_tol")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: prm
      real(c_double), value :: N, mesh_tol
      type(c_ptr) :: out
      integer(c_int) :: fw_case_create_for_mesh_tol
    end function
    subroutine fw_case_destroy(c) bind(C, name="fw_case_destroy")
      import :: c_ptr
      type(c_ptr), value :: c
    end subroutine
    function fw_case_errmsg(c) bind(C, name="fw_case_errmsg")
      import :: c_ptr
      type(c_ptr), value :: c
      type(c_ptr) :: fw_case_errmsg
    end function
    function fw_step_cycle(c) bind(C, name="fw_step_cycle")
      import :: c_int, c_ptr
      type(c_ptr), value :: c
      integer(c_int) :: fw_step_cycle
    end function
    function fw_step_block(c, dN) bind(C, name="fw_step_block")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double), value :: dN
      integer(c_int) :: fw_step_block
    end function
    function fw_advance(c, N_target) bind(C, name="fw_advance")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double), value :: N_target
      integer(c_int) :: fw_advance
    end function
    function fw_advance_to_steady_state(c, N_max) &
        bind(C, name="fw_advance_to_steady_state")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double), value :: N_max
      integer(c_int) :: fw_advance_to_steady_state
    end function

    function fw_estimate_mesh_error(c) bind(C, name="fw_estimate_mesh_error")
      import :: c_int, c_ptr
      type(c_ptr), value :: c
      integer(c_int) :: fw_estimate_mesh_error
    end function
    function fw_get_scalar_error(c, key, kind, err) &
        bind(C, name="fw_get_scalar_error")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      integer(c_int), value :: key, kind
      real(c_double), intent(out) :: err
      integer(c_int) :: fw_get_scalar_error
    end function
    function fw_get_field_error(c, field, kind, n, x, out) &
        bind(C, name="fw_get_field_error")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_int), value :: field, kind
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_field_error
    end function

    function fw_get_field(c, field, n, x, out) bind(C, name="fw_get_field")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_int), value :: field
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_field
    end function
    function fw_get_pressure(c, n, x, out) bind(C, name="fw_get_pressure")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_pressure
    end function
    function fw_get_shear(c, n, x, out) bind(C, name="fw_get_shear")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_shear
    end function
    function fw_get_slip(c, n, x, out) bind(C, name="fw_get_slip")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_slip
    end function
    function fw_get_wear(c, n, x, out) bind(C, name="fw_get_wear")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_wear
    end function
    function fw_get_sigma_xx(c, n, x, out) bind(C, name="fw_get_sigma_xx")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_sigma_xx
    end function
    function fw_get_asymptotic_field(c, field, n, x, out) &
        bind(C, name="fw_get_asymptotic_field")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_int), value :: field
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_get_asymptotic_field
    end function
    function fw_get_scalar(c, key, value) bind(C, name="fw_get_scalar")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      integer(c_int), value :: key
      real(c_double) :: value
      integer(c_int) :: fw_get_scalar
    end function
    function fw_get_cycles(c, v) bind(C, name="fw_get_cycles")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: v
      integer(c_int) :: fw_get_cycles
    end function
    function fw_get_half_width(c, v) bind(C, name="fw_get_half_width")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: v
      integer(c_int) :: fw_get_half_width
    end function
    function fw_get_stick_half_width(c, v) bind(C, name="fw_get_stick_half_width")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: v
      integer(c_int) :: fw_get_stick_half_width
    end function
    function fw_get_wear_volume(c, v) bind(C, name="fw_get_wear_volume")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: v
      integer(c_int) :: fw_get_wear_volume
    end function
    function fw_get_removed_volume(c, v) bind(C, name="fw_get_removed_volume")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double) :: v
      integer(c_int) :: fw_get_removed_volume
    end function
    function fw_get_nodes(c, cap, x, count) bind(C, name="fw_get_nodes")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: cap
      real(c_double), intent(out) :: x(*)
      integer(c_size_t) :: count
      integer(c_int) :: fw_get_nodes
    end function

    ! ---- general profiles
    function fw_params_set_profile_table(prm, n, x, f) &
        bind(C, name="fw_params_set_profile_table")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: prm
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), f(*)
      integer(c_int) :: fw_params_set_profile_table
    end function
    function fw_params_set_profile_function(prm, fn, user) &
        bind(C, name="fw_params_set_profile_function")
      import :: c_int, c_ptr, c_funptr
      type(c_ptr), value :: prm
      type(c_funptr), value :: fn
      type(c_ptr), value :: user
      integer(c_int) :: fw_params_set_profile_function
    end function
    function fw_params_clear_profile(prm) bind(C, name="fw_params_clear_profile")
      import :: c_int, c_ptr
      type(c_ptr), value :: prm
      integer(c_int) :: fw_params_clear_profile
    end function
  end interface

  ! The profile function type fw_profile_fn: f(x) and f'(x) at x >= 0;
  ! return 0, or non-zero for a failure. Write it with bind(C) and pass it
  ! with c_funloc.
  abstract interface
    function fw_profile_fn(x, user, f, fprime) bind(C)
      import :: c_int, c_ptr, c_double
      real(c_double), value :: x
      type(c_ptr), value :: user
      real(c_double), intent(out) :: f, fprime
      integer(c_int) :: fw_profile_fn
    end function
  end interface
  ! ---- the load cycle, stresses below the surface, fatigue parameters
  integer(c_int), parameter :: FW_BRANCH_UNLOAD = 0, FW_BRANCH_RELOAD = 1
  integer(c_int), parameter :: FW_FATIGUE_SWT = 1, FW_FATIGUE_FINDLEY = 2, &
    FW_FATIGUE_FATEMI_SOCIE = 4
  ! fw_fatigue_constants
  type, bind(C) :: fw_fatigue_constants
    integer(c_int) :: criteria = 0 ! unsigned in C: FW_FATIGUE_* bits
    real(c_double) :: nu = 0, k_findley = 0, k_fs = 0, sigma_y = 0
  end type
  interface
    function fw_cycle_get_shear(c, branch, load_ratio, n, x, out) &
        bind(C, name="fw_cycle_get_shear")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_int), value :: branch
      real(c_double), value :: load_ratio
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_cycle_get_shear
    end function
    function fw_cycle_get_stress(c, branch, load_ratio, nu, n, x, z, out) &
        bind(C, name="fw_cycle_get_stress")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_int), value :: branch
      real(c_double), value :: load_ratio, nu
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), z(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_cycle_get_stress
    end function
    function fw_cycle_get_stress_history(c, m, nu, n, x, z, out) &
        bind(C, name="fw_cycle_get_stress_history")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: m
      real(c_double), value :: nu
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), z(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_cycle_get_stress_history
    end function
    function fw_fatigue_parameters(c, k, m, n, x, z, out) &
        bind(C, name="fw_fatigue_parameters")
      import :: c_int, c_ptr, c_double, c_size_t, fw_fatigue_constants
      type(c_ptr), value :: c
      type(fw_fatigue_constants), intent(in) :: k
      integer(c_size_t), value :: m, n
      real(c_double), intent(in) :: x(*), z(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_fatigue_parameters
    end function
    function fw_fatigue_ruiz(c, m, n, x, out) bind(C, name="fw_fatigue_ruiz")
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t), value :: m, n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_fatigue_ruiz
    end function
    function fw_fatigue_critical_distance(c, k, m, L, beta, n, x, z, out) &
        bind(C, name="fw_fatigue_critical_distance")
      import :: c_int, c_ptr, c_double, c_size_t, fw_fatigue_constants
      type(c_ptr), value :: c
      type(fw_fatigue_constants), intent(in) :: k
      integer(c_size_t), value :: m
      real(c_double), value :: L, beta
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), z(*)
      real(c_double), intent(out) :: out(*)
      integer(c_int) :: fw_fatigue_critical_distance
    end function
    function fw_get_singularity_strengths(c, K_p, K_q, K_sigma) &
        bind(C, name="fw_get_singularity_strengths")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: c
      real(c_double), intent(out) :: K_p, K_q, K_sigma
      integer(c_int) :: fw_get_singularity_strengths
    end function
  end interface
end module fretwear_c
