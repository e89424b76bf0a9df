! High-level Fortran 2003 interface to fretwear: derived types with
! type-bound procedures over the raw bind(C) layer (module fretwear_c).
! Every procedure takes an optional trailing ierr (as LAPACK's INFO): when it
! is present the status is returned there (FW_OK = 0 on success) and the
! message can be read with errmsg(); when it is absent an error stops the
! program with the library's message. Destroy is explicit and idempotent.
module fretwear
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: error_unit
  use fretwear_c
  implicit none
  private
  public :: fw_params_t, fw_case_t, fw_c_string, fw_version
  ! every constant of the C API, under the same names
  public :: FW_OK, FW_ERR_NULL, FW_ERR_BAD_PARAM, FW_ERR_MISSING_PARAM, &
    FW_ERR_UNKNOWN_KEY, FW_ERR_MESH, FW_ERR_NO_CONVERGENCE, &
    FW_ERR_STEP_REJECTED, FW_ERR_SINGULAR, FW_ERR_NOMEM, FW_ERR_BAD_ARGUMENT, &
    FW_ERR_DOMAIN, FW_UNITS_DIMENSIONLESS, FW_UNITS_SI, FW_P_BAR, FW_Q_BAR, &
    FW_KW_BAR, FW_D_BAR, FW_KAPPA_BAR, FW_KT_BAR, FW_GAMMA, FW_MU, FW_E, FW_NU, &
    FW_R, FW_D, FW_P, FW_Q_STAR, FW_KW, FW_KAPPA, FW_KT, FW_NODES, FW_SCHEME, &
    FW_RTOL, FW_ATOL, FW_MESH_REFINE, FW_SCALAR_N_STEADY, FW_SCALAR_STEPS, FW_SCALAR_REJECTED, &
    FW_SCALAR_ITERATIONS, FW_SCALAR_FACTORIZATIONS, FW_SCALAR_NODES, &
    FW_ERROR_TIME, FW_ERROR_MESH, FW_ERROR_TOTAL, &
    FW_SCHEME_TRAPEZOID, FW_SCHEME_BDF2, FW_FIELD_PRESSURE, FW_FIELD_SHEAR, &
    FW_FIELD_SLIP, FW_FIELD_WEAR, FW_FIELD_SIGMA_XX, FW_SCALAR_N, FW_SCALAR_A, &
    FW_SCALAR_C_STAR, FW_SCALAR_W, FW_SCALAR_W_REMOVED, FW_SCALAR_A0, &
    FW_SCALAR_A_INF, FW_SCALAR_W_INF, FW_SCALAR_W_REMOVED_INF, FW_SCALAR_P_MAX, &
    FW_SCALAR_P_MIN_RAW, FW_SCALAR_A0_DISCRETE, FW_SCALAR_DN_LAST, &
    FW_SCALAR_NEWTON_ITERS
  ! general profiles: the function type of set_profile_function
  public :: fw_profile_fn
  ! the load cycle and the fatigue parameters
  public :: fw_fatigue_constants, FW_BRANCH_UNLOAD, FW_BRANCH_RELOAD, &
    FW_FATIGUE_SWT, FW_FATIGUE_FINDLEY, FW_FATIGUE_FATEMI_SOCIE

  ! what the private routine fields returns
  integer, parameter :: FIELD_NOW = 0, FIELD_ASYMPTOTIC = 1, FIELD_ERROR = 2

  type :: fw_params_t
    type(c_ptr) :: ptr = c_null_ptr
  contains
    procedure :: create => params_create
    procedure :: set => params_set
    procedure :: errmsg => params_errmsg
    procedure :: destroy => params_destroy
    ! general profiles
    procedure :: set_profile_table => params_set_profile_table
    procedure :: set_profile_function => params_set_profile_function
    procedure :: clear_profile => params_clear_profile
  end type

  type :: fw_case_t
    type(c_ptr) :: ptr = c_null_ptr
  contains
    procedure :: create => case_create
    procedure :: create_for_mesh_tol => case_create_for_mesh_tol
    procedure :: step_cycle => case_step_cycle
    procedure :: step_block => case_step_block
    procedure :: advance => case_advance
    procedure :: advance_to_steady_state => case_advance_to_steady_state
    procedure :: estimate_mesh_error => case_estimate_mesh_error
    procedure :: scalar_error => case_scalar_error
    procedure :: field_error => case_field_error
    procedure :: field => case_field
    procedure :: pressure => case_pressure
    procedure :: shear => case_shear
    procedure :: slip => case_slip
    procedure :: wear => case_wear
    procedure :: sigma_xx => case_sigma_xx
    procedure :: asymptotic => case_asymptotic
    procedure :: scalar => case_scalar
    procedure :: node_count => case_node_count
    procedure :: nodes => case_nodes
    procedure :: errmsg => case_errmsg
    procedure :: destroy => case_destroy
    ! the load cycle, stresses below the surface, fatigue parameters
    procedure :: cycle_shear => case_cycle_shear
    procedure :: stress => case_stress
    procedure :: stress_history => case_stress_history
    procedure :: fatigue => case_fatigue
    procedure :: critical_distance => case_critical_distance
    procedure :: ruiz => case_ruiz
    procedure :: singularity_strengths => case_singularity_strengths
  end type

contains

  !> A C string (owned by the library) as a Fortran string.
  function fw_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: n
    interface
      function strlen(str) bind(C, name="strlen")
        import :: c_ptr, c_size_t
        type(c_ptr), value :: str
        integer(c_size_t) :: strlen
      end function
    end interface
    if (.not. c_associated(p)) then
      s = ''
      return
    end if
    n = int(strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(n) :: s)
    s = transfer(chars(1:n), s)
  end function

  !> "major.minor.patch" of the linked library.
  function fw_version() result(s)
    character(:), allocatable :: s
    s = fw_c_string(fw_version_string())
  end function

  ! Report a status: into ierr if present, else stop with the message.
  subroutine report(status, msg, ierr)
    integer(c_int), intent(in) :: status
    character(*), intent(in) :: msg
    integer, intent(out), optional :: ierr
    if (present(ierr)) then
      ierr = int(status)
    else if (status /= FW_OK) then
      write (error_unit, '(a)') 'fretwear: ' // msg
      error stop 1
    end if
  end subroutine

  ! ------------------------------------------------------------ parameters

  subroutine params_create(self, units, ierr)
    class(fw_params_t), intent(inout) :: self
    integer, intent(in) :: units
    integer, intent(out), optional :: ierr
    integer(c_int) :: st
    call self%destroy()
    st = fw_params_create(int(units, c_int), self%ptr)
    call report(st, fw_c_string(fw_strerror(st)), ierr)
  end subroutine

  subroutine params_set(self, key, value, ierr)
    class(fw_params_t), intent(inout) :: self
    integer, intent(in) :: key
    real(c_double), intent(in) :: value
    integer, intent(out), optional :: ierr
    integer(c_int) :: st
    st = fw_params_set(self%ptr, int(key, c_int), value)
    call report(st, self%errmsg(), ierr)
  end subroutine

  function params_errmsg(self) result(s)
    class(fw_params_t), intent(in) :: self
    character(:), allocatable :: s
    s = fw_c_string(fw_params_errmsg(self%ptr))
  end function

  subroutine params_destroy(self)
    class(fw_params_t), intent(inout) :: self
    call fw_params_destroy(self%ptr)
    self%ptr = c_null_ptr
  end subroutine

  ! ------------------------------------------------------------ general profiles

  !> A tabulated profile (x(1) = 0, x ascending, f non-decreasing, size >= 4),
  !> in the set's length unit; the arrays are copied.
  subroutine params_set_profile_table(self, x, f, ierr)
    class(fw_params_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:), f(:)
    integer, intent(out), optional :: ierr
    integer(c_int) :: st
    if (size(x) /= size(f)) then
      call report(FW_ERR_BAD_ARGUMENT, 'set_profile_table: x and f differ in size', &
                  ierr)
      return
    end if
    st = fw_params_set_profile_table(self%ptr, int(size(x), c_size_t), x, f)
    call report(st, self%errmsg(), ierr)
  end subroutine

  !> A profile function: fn is a bind(C) function with the interface
  !> fw_profile_fn; user (default: none) is passed to it as is and must stay
  !> valid while cases made from this set exist.
  subroutine params_set_profile_function(self, fn, user, ierr)
    class(fw_params_t), intent(inout) :: self
    procedure(fw_profile_fn) :: fn
    type(c_ptr), intent(in), optional :: user
    integer, intent(out), optional :: ierr
    type(c_ptr) :: u
    integer(c_int) :: st
    u = c_null_ptr
    if (present(user)) u = user
    st = fw_params_set_profile_function(self%ptr, c_funloc(fn), u)
    call report(st, self%errmsg(), ierr)
  end subroutine

  !> Back to the flat punch with rounded edges (7.1).
  subroutine params_clear_profile(self, ierr)
    class(fw_params_t), intent(inout) :: self
    integer, intent(out), optional :: ierr
    call report(fw_params_clear_profile(self%ptr), self%errmsg(), ierr)
  end subroutine

  ! ------------------------------------------------------------ case

  subroutine case_create(self, prm, ierr)
    class(fw_case_t), intent(inout) :: self
    type(fw_params_t), intent(inout) :: prm
    integer, intent(out), optional :: ierr
    integer(c_int) :: st
    call self%destroy()
    st = fw_case_create(prm%ptr, self%ptr)
    call report(st, prm%errmsg(), ierr)
  end subroutine

  ! The case at N on a mesh chosen for a relative mesh error mesh_tol of
  ! a(N) and W(N) (fw_case_create_for_mesh_tol).
  subroutine case_create_for_mesh_tol(self, prm, N, mesh_tol, ierr)
    class(fw_case_t), intent(inout) :: self
    type(fw_params_t), intent(inout) :: prm
    real(c_double), intent(in) :: N, mesh_tol
    integer, intent(out), optional :: ierr
    integer(c_int) :: st
    call self%destroy()
    st = fw_case_create_for_mesh_tol(prm%ptr, N, mesh_tol, self%ptr)
    call report(st, prm%errmsg(), ierr)
  end subroutine

  subroutine case_step_cycle(self, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(out), optional :: ierr
    call report(fw_step_cycle(self%ptr), self%errmsg(), ierr)
  end subroutine

  subroutine case_step_block(self, dN, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: dN
    integer, intent(out), optional :: ierr
    call report(fw_step_block(self%ptr, dN), self%errmsg(), ierr)
  end subroutine

  !> Advance to N_target under error control (huge(1.0_c_double) * 2, i.e.
  !> +infinity: the closed-form asymptote).
  subroutine case_advance(self, N_target, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: N_target
    integer, intent(out), optional :: ierr
    call report(fw_advance(self%ptr, N_target), self%errmsg(), ierr)
  end subroutine

  !> Advance until the running-in has ended (FW_SCALAR_N_STEADY), or N_max.
  subroutine case_advance_to_steady_state(self, N_max, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: N_max
    integer, intent(out), optional :: ierr
    call report(fw_advance_to_steady_state(self%ptr, N_max), self%errmsg(), ierr)
  end subroutine

  !> Bring the mesh-error companion (2n elements) to the case's N.
  subroutine case_estimate_mesh_error(self, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(out), optional :: ierr
    call report(fw_estimate_mesh_error(self%ptr), self%errmsg(), ierr)
  end subroutine

  !> Error estimate (FW_ERROR_*) of a scalar FW_SCALAR_*.
  function case_scalar_error(self, key, kind, ierr) result(e)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: key, kind
    integer, intent(out), optional :: ierr
    real(c_double) :: e
    e = 0
    call report(fw_get_scalar_error(self%ptr, int(key, c_int), int(kind, c_int), e), &
                self%errmsg(), ierr)
  end function

  !> Error estimate (FW_ERROR_*) of a field FW_FIELD_* at the points x.
  subroutine case_field_error(self, field, kind, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: field, kind
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call fields(self, FIELD_ERROR, field, kind, x, out, ierr)
  end subroutine

  !> A field (FW_FIELD_*) at the points x; out must be as long as x.
  subroutine case_field(self, field, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: field
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call fields(self, FIELD_NOW, field, 0, x, out, ierr)
  end subroutine

  ! The current field (FIELD_NOW), the asymptotic one (FIELD_ASYMPTOTIC) or
  ! the error estimate of kind FW_ERROR_* (FIELD_ERROR) at x.
  subroutine fields(self, which, field, kind, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: which, field, kind
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    real(c_double) :: xc(size(x)), oc(size(x))
    integer(c_int) :: st
    integer(c_size_t) :: n
    if (size(out) < size(x)) then
      call report(FW_ERR_BAD_ARGUMENT, 'out is shorter than x', ierr)
      return
    end if
    xc = x
    n = size(x, kind=c_size_t)
    select case (which)
    case (FIELD_ASYMPTOTIC)
      st = fw_get_asymptotic_field(self%ptr, int(field, c_int), n, xc, oc)
    case (FIELD_ERROR)
      st = fw_get_field_error(self%ptr, int(field, c_int), int(kind, c_int), &
                              n, xc, oc)
    case default
      st = fw_get_field(self%ptr, int(field, c_int), n, xc, oc)
    end select
    if (st == FW_OK) out(1:size(x)) = oc
    call report(st, self%errmsg(), ierr)
  end subroutine

  subroutine case_pressure(self, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call self%field(int(FW_FIELD_PRESSURE), x, out, ierr)
  end subroutine

  subroutine case_shear(self, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call self%field(int(FW_FIELD_SHEAR), x, out, ierr)
  end subroutine

  subroutine case_slip(self, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call self%field(int(FW_FIELD_SLIP), x, out, ierr)
  end subroutine

  subroutine case_wear(self, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call self%field(int(FW_FIELD_WEAR), x, out, ierr)
  end subroutine

  subroutine case_sigma_xx(self, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call self%field(int(FW_FIELD_SIGMA_XX), x, out, ierr)
  end subroutine

  !> The asymptotic (N -> infinity) field FW_FIELD_* at the points x.
  subroutine case_asymptotic(self, field, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: field
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    call fields(self, FIELD_ASYMPTOTIC, field, 0, x, out, ierr)
  end subroutine

  !> A scalar FW_SCALAR_* (N, a, c*, W, ...).
  function case_scalar(self, key, ierr) result(v)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: key
    integer, intent(out), optional :: ierr
    real(c_double) :: v
    v = 0
    call report(fw_get_scalar(self%ptr, int(key, c_int), v), self%errmsg(), ierr)
  end function

  !> Number of nodes of the current state (mesh nodes in [0, a(N)]).
  function case_node_count(self, ierr) result(n)
    class(fw_case_t), intent(inout) :: self
    integer, intent(out), optional :: ierr
    integer :: n
    integer(c_size_t) :: cnt
    real(c_double) :: dummy(1)
    cnt = 0
    call report(fw_get_nodes(self%ptr, 0_c_size_t, dummy, cnt), self%errmsg(), ierr)
    n = int(cnt)
  end function

  !> The nodes of the current state into x (size(x) >= node_count()).
  subroutine case_nodes(self, x, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(out) :: x(:)
    integer, intent(out), optional :: ierr
    integer(c_size_t) :: cnt
    real(c_double) :: xc(size(x))
    integer(c_int) :: st
    st = fw_get_nodes(self%ptr, size(x, kind=c_size_t), xc, cnt)
    if (st == FW_OK .and. cnt > size(x, kind=c_size_t)) then
      call report(FW_ERR_BAD_ARGUMENT, 'x is shorter than node_count()', ierr)
      return
    end if
    if (st == FW_OK) x = xc
    call report(st, self%errmsg(), ierr)
  end subroutine

  function case_errmsg(self) result(s)
    class(fw_case_t), intent(in) :: self
    character(:), allocatable :: s
    s = fw_c_string(fw_case_errmsg(self%ptr))
  end function

  subroutine case_destroy(self)
    class(fw_case_t), intent(inout) :: self
    call fw_case_destroy(self%ptr)
    self%ptr = c_null_ptr
  end subroutine
  ! ------------------------------------------------------------ load cycle

  !> The arrays of a point call: z (if given) as long as x, out long enough.
  function points_ok(nx, nz, nout, per, ierr) result(ok)
    integer, intent(in) :: nx, nz, nout, per
    integer, intent(out), optional :: ierr
    logical :: ok
    ok = nz == nx .and. nout >= per * nx
    if (.not. ok) call report(FW_ERR_BAD_ARGUMENT, &
      'z must be as long as x and out hold the results of every point', ierr)
  end function

  !> Shear q(x, Q) at Q = load_ratio Q* on a branch (FW_BRANCH_*).
  subroutine case_cycle_shear(self, branch, load_ratio, x, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: branch
    real(c_double), intent(in) :: load_ratio, x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(out), optional :: ierr
    if (.not. points_ok(size(x), size(x), size(out), 1, ierr)) return
    call report(fw_cycle_get_shear(self%ptr, int(branch, c_int), load_ratio, &
      size(x, kind=c_size_t), x, out), self%errmsg(), ierr)
  end subroutine

  !> Stresses at (x(i), z(i)) at Q = load_ratio Q*: out(1:4, i) = sxx, szz,
  !> sxz, syy.
  subroutine case_stress(self, branch, load_ratio, nu, x, z, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: branch
    real(c_double), intent(in) :: load_ratio, nu, x(:), z(:)
    real(c_double), intent(out) :: out(:, :)
    integer, intent(out), optional :: ierr
    if (.not. points_ok(size(x), size(z), size(out), 4, ierr)) return
    call report(fw_cycle_get_stress(self%ptr, int(branch, c_int), load_ratio, &
      nu, size(x, kind=c_size_t), x, z, out), self%errmsg(), ierr)
  end subroutine

  !> The whole cycle, m instants per branch: out(1:4, j, branch + 1, i).
  subroutine case_stress_history(self, m, nu, x, z, out, ierr)
    class(fw_case_t), intent(inout) :: self
    integer, intent(in) :: m
    real(c_double), intent(in) :: nu, x(:), z(:)
    real(c_double), intent(out) :: out(:, :, :, :)
    integer, intent(out), optional :: ierr
    if (.not. points_ok(size(x), size(z), size(out), 8 * m, ierr)) return
    call report(fw_cycle_get_stress_history(self%ptr, int(m, c_size_t), nu, &
      size(x, kind=c_size_t), x, z, out), self%errmsg(), ierr)
  end subroutine

  !> SWT, Findley, Fatemi-Socie and their planes over m instants per branch
  !> (default 21): out(1:6, i).
  subroutine case_fatigue(self, k, x, z, out, m, ierr)
    class(fw_case_t), intent(inout) :: self
    type(fw_fatigue_constants), intent(in) :: k
    real(c_double), intent(in) :: x(:), z(:)
    real(c_double), intent(out) :: out(:, :)
    integer, intent(in), optional :: m
    integer, intent(out), optional :: ierr
    integer(c_size_t) :: mm
    mm = 21
    if (present(m)) mm = int(m, c_size_t)
    if (.not. points_ok(size(x), size(z), size(out), 6, ierr)) return
    call report(fw_fatigue_parameters(self%ptr, k, mm, size(x, kind=c_size_t), &
      x, z, out), self%errmsg(), ierr)
  end subroutine

  !> Point (out(1:3, i)) and line (out(4:6, i)) method averages over the
  !> critical distance L along beta degrees into the body.
  subroutine case_critical_distance(self, k, L, beta, x, z, out, m, ierr)
    class(fw_case_t), intent(inout) :: self
    type(fw_fatigue_constants), intent(in) :: k
    real(c_double), intent(in) :: L, beta, x(:), z(:)
    real(c_double), intent(out) :: out(:, :)
    integer, intent(in), optional :: m
    integer, intent(out), optional :: ierr
    integer(c_size_t) :: mm
    mm = 21
    if (present(m)) mm = int(m, c_size_t)
    if (.not. points_ok(size(x), size(z), size(out), 6, ierr)) return
    call report(fw_fatigue_critical_distance(self%ptr, k, mm, L, beta, &
      size(x, kind=c_size_t), x, z, out), self%errmsg(), ierr)
  end subroutine

  !> Ruiz's F2 at surface points x over m instants per branch (default 21).
  subroutine case_ruiz(self, x, out, m, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(in) :: x(:)
    real(c_double), intent(out) :: out(:)
    integer, intent(in), optional :: m
    integer, intent(out), optional :: ierr
    integer(c_size_t) :: mm
    mm = 21
    if (present(m)) mm = int(m, c_size_t)
    if (.not. points_ok(size(x), size(x), size(out), 1, ierr)) return
    call report(fw_fatigue_ruiz(self%ptr, mm, size(x, kind=c_size_t), x, out), &
      self%errmsg(), ierr)
  end subroutine

  !> The strengths K_p, K_q, K_sigma of the singularities at +-c*.
  subroutine case_singularity_strengths(self, K_p, K_q, K_sigma, ierr)
    class(fw_case_t), intent(inout) :: self
    real(c_double), intent(out) :: K_p, K_q, K_sigma
    integer, intent(out), optional :: ierr
    call report(fw_get_singularity_strengths(self%ptr, K_p, K_q, K_sigma), &
      self%errmsg(), ierr)
  end subroutine
end module fretwear
